#include "tsLicCommand.h"

#include "tsLicSurface.h"

#include "tsNRoSyLICPicture.h"
#include "vtkNRoSyLIC2D.h"

#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkXMLGenericDataObjectReader.h"
#include "vtksys/SystemTools.hxx"

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace tensorscope::cli
{

const char* LicUsage()
{
  return "Usage: tensorscope lic [options]\n"
         "       tensorscope lic --surface MESH [options]\n"
         "N-RoSy line integral convolution (thesis 4.1) of a planar N-RoSy field, written as a PNG.\n"
         "Without --input: the built-in planar 4-RoSy with several singularities (Fig. 4.1),\n"
         "singularities overlaid (positive yellow, negative cyan).\n"
         "With --surface: the field painted on a surface by the GPU mapper vtkNRoSySurfaceLICMapper\n"
         "(4.1.3; off-screen OpenGL, needs an X display: xvfb-run -a), lit, with positive\n"
         "singularities yellow, negative cyan and separatrices red.\n"
         "      --surface MESH     plane, disk, sphere, torus, genus2, two-cubes, tetrahedron, cube,\n"
         "                         octahedron, icosahedron, dodecahedron, bunny ($TENSORSCOPE_DATA/\n"
         "                         meshes/bunny.off) or a .off/.obj/.vtp/.vtk file. The field: --array,\n"
         "                         else a Platonic solid's natural field (its N), else a 3D field\n"
         "                         projected onto the surface (N = --order, default 4): sphere: a\n"
         "                         rotation (2 singularities), torus: twisting twice along the ring\n"
         "                         (none), files: a constant direction, others: a smooth field\n"
         "      --resolution R     of a procedural mesh (default sphere 4, torus 24, plane 64, else 3)\n"
         "      --azimuth A        camera azimuth in degrees (default 30)\n"
         "      --elevation E      camera elevation in degrees (default 30)\n"
         "      --zoom Z           camera zoom (default 1)\n"
         "      --no-lighting      unlit LIC gray values\n"
         "      (--noise R: a tiled R x R noise texture, default one texel per pixel;\n"
         "       --no-singularities: no overlays; --fast and --input do not apply)\n"
         "  -i, --input FILE       image data in the XY plane (.vti) or a planar triangle mesh (.vtp)\n"
         "  -a, --array NAME       point array of member vectors (default: active vectors / first 2-3 component array)\n"
         "  -n, --order N          order of the N-RoSy (default: the input's RoSyOrder; 4 for the built-in field)\n"
         "  -s, --size S           pixels of the built-in field or of a mesh's image (default 512)\n"
         "  -k, --kernel L         kernel length in pixels (default 20)\n"
         "      --step H           integration step in pixels (default 0.5)\n"
         "      --noise R          noise texels along x (default: one per pixel)\n"
         "      --seed S           noise seed (default 1)\n"
         "      --enhancement E    contrast enhancement factor (default 1.4)\n"
         "      --no-correction    no contrast correction (eq. 4.3)\n"
         "      --naive            the naive N-RoSy LIC (4.2) instead\n"
         "      --fast             fast LIC (streamline reuse)\n"
         "      --no-singularities no overlay on the built-in field\n"
         "  -o, --output FILE      the PNG to write (default nrosy-lic.png)\n"
         "  -h, --help             this text\n";
}

namespace
{
bool ParseNumber(const std::string& text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end && *end == '\0';
}
} // namespace

int RunLic(int argc, char* argv[])
{
  std::string input, array, output = "nrosy-lic.png";
  int order = 0, size = 512;
  double kernel = 20.0, step = 0.5, enhancement = 1.4, seed = 1, noise = 0;
  bool correction = true, naive = false, fast = false, overlay = true;
  SurfaceLicOptions surface;
  bool onSurface = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&](double& v) {
      if (i + 1 >= argc || !ParseNumber(argv[i + 1], v))
      {
        std::cerr << "tensorscope lic: " << a << " needs a number\n" << LicUsage();
        return false;
      }
      ++i;
      return true;
    };
    auto text = [&](std::string& v) {
      if (i + 1 >= argc)
      {
        std::cerr << "tensorscope lic: " << a << " needs a value\n" << LicUsage();
        return false;
      }
      v = argv[++i];
      return true;
    };
    double number = 0.0;
    if (a == "-h" || a == "--help")
    {
      std::cout << LicUsage();
      return 0;
    }
    else if (a == "-i" || a == "--input")
    {
      if (!text(input))
        return 2;
    }
    else if (a == "-a" || a == "--array")
    {
      if (!text(array))
        return 2;
    }
    else if (a == "-o" || a == "--output")
    {
      if (!text(output))
        return 2;
    }
    else if (a == "-n" || a == "--order")
    {
      if (!value(number))
        return 2;
      order = static_cast<int>(number);
    }
    else if (a == "-s" || a == "--size")
    {
      if (!value(number))
        return 2;
      size = static_cast<int>(number);
    }
    else if (a == "-k" || a == "--kernel")
    {
      if (!value(kernel))
        return 2;
    }
    else if (a == "--step")
    {
      if (!value(step))
        return 2;
    }
    else if (a == "--noise")
    {
      if (!value(noise))
        return 2;
    }
    else if (a == "--seed")
    {
      if (!value(seed))
        return 2;
    }
    else if (a == "--enhancement")
    {
      if (!value(enhancement))
        return 2;
    }
    else if (a == "--surface")
    {
      if (!text(surface.Surface))
        return 2;
      onSurface = true;
    }
    else if (a == "--resolution")
    {
      if (!value(number))
        return 2;
      surface.Resolution = static_cast<int>(number);
    }
    else if (a == "--azimuth")
    {
      if (!value(surface.Azimuth))
        return 2;
    }
    else if (a == "--elevation")
    {
      if (!value(surface.Elevation))
        return 2;
    }
    else if (a == "--zoom")
    {
      if (!value(surface.Zoom))
        return 2;
      if (surface.Zoom <= 0.0)
      {
        std::cerr << "tensorscope lic: --zoom must be positive\n";
        return 2;
      }
    }
    else if (a == "--no-lighting")
      surface.Lighting = false;
    else if (a == "--no-correction")
      correction = false;
    else if (a == "--naive")
      naive = true;
    else if (a == "--fast")
      fast = true;
    else if (a == "--no-singularities")
      overlay = false;
    else
    {
      std::cerr << "tensorscope lic: unknown option " << a << "\n" << LicUsage();
      return 2;
    }
  }
  if (size < 2 || size > 16384)
  {
    std::cerr << "tensorscope lic: --size must be between 2 and 16384\n";
    return 2;
  }
  if (onSurface)
  {
    if (!input.empty() || fast)
    {
      std::cerr << "tensorscope lic: --surface does not take --input or --fast\n" << LicUsage();
      return 2;
    }
    if (order < 0)
    {
      std::cerr << "tensorscope lic: the order N must be positive (got " << order << ")\n";
      return 2;
    }
    if (surface.Resolution > 64)
    {
      std::cerr << "tensorscope lic: --resolution must be between 0 and 64\n";
      return 2;
    }
    surface.Array = array;
    surface.Output = output;
    surface.Order = order;
    surface.Size = size;
    surface.Kernel = kernel;
    surface.Step = step;
    surface.Noise = static_cast<int>(noise);
    surface.Seed = static_cast<int>(seed);
    surface.Enhancement = enhancement;
    surface.Correction = correction;
    surface.Naive = naive;
    surface.Overlays = overlay;
    return RunSurfaceLic(surface);
  }

  vtkSmartPointer<vtkDataObject> data;
  std::vector<tensorscope::PixelSingularity> singularities;
  if (input.empty())
  {
    const int n = order != 0 ? order : 4;
    if (n <= 0)
    {
      std::cerr << "tensorscope lic: the order N must be positive (got " << n << ")\n";
      return 2;
    }
    const std::vector<tensorscope::RoSyDesignElement> design = tensorscope::Figure41Design();
    const tensorscope::RoSyImage f = tensorscope::SampleBasisField(design, n, size);
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(size, size, 1);
    image->SetOrigin(-1.0, -1.0, 0.0);
    image->SetSpacing(2.0 / (size - 1), 2.0 / (size - 1), 1.0);
    vtkNew<vtkDoubleArray> v;
    v->SetName("member");
    v->SetNumberOfComponents(3);
    v->SetNumberOfTuples(static_cast<vtkIdType>(f.W.size()));
    for (size_t i = 0; i < f.W.size(); ++i)
    {
      const Eigen::Vector2d m = tensorscope::MemberOf(std::complex<double>(f.W[i].real(), f.W[i].imag()), n, 0);
      v->SetTuple3(static_cast<vtkIdType>(i), m.x(), m.y(), 0.0);
    }
    image->GetPointData()->SetVectors(v);
    data = image;
    order = n;
    if (overlay)
    {
      singularities = tensorscope::BasisFieldSingularities(design, n, size);
    }
  }
  else
  {
    if (!vtksys::SystemTools::FileExists(input))
    {
      std::cerr << "tensorscope lic: cannot read " << input << ": no such file\n";
      return 1;
    }
    vtkNew<vtkXMLGenericDataObjectReader> reader;
    reader->SetFileName(input.c_str());
    reader->Update();
    data = reader->GetOutputDataObject(0);
    if (!vtkDataSet::SafeDownCast(data))
    {
      std::cerr << "tensorscope lic: " << input << " holds no image data or mesh\n";
      return 1;
    }
  }

  vtkNew<vtkNRoSyLIC2D> lic;
  lic->SetInputData(data);
  if (!array.empty())
  {
    lic->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, array.c_str());
  }
  lic->SetOrder(order);
  lic->SetResolution(size);
  lic->SetKernelLength(kernel);
  lic->SetStepSize(step);
  lic->SetNoiseResolution(static_cast<int>(noise));
  lic->SetSeed(static_cast<int>(seed));
  lic->SetContrastCorrection(correction);
  lic->SetContrastEnhancement(enhancement);
  lic->SetNaive(naive);
  lic->SetFastLIC(fast);
  lic->Update();
  vtkImageData* out = lic->GetOutput();
  auto* values = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("LIC"));
  if (!values)
  {
    std::cerr << "tensorscope lic: the N-RoSy LIC failed (see the error above)\n";
    return 1;
  }
  int dims[3];
  out->GetDimensions(dims);
  const std::vector<float> lic01(values->GetPointer(0), values->GetPointer(0) + values->GetNumberOfTuples());
  const std::vector<uint8_t> rgb = tensorscope::LICPicture(lic01, dims[0], dims[1], singularities, std::max(3.0, size / 64.0));
  vtkNew<vtkImageData> picture;
  picture->SetDimensions(dims[0], dims[1], 1);
  picture->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::copy(rgb.begin(), rgb.end(), static_cast<uint8_t*>(picture->GetScalarPointer()));
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(picture);
  writer->SetFileName(output.c_str());
  writer->Write();
  if (writer->GetErrorCode() != 0 || !vtksys::SystemTools::FileExists(output))
  {
    std::cerr << "tensorscope lic: cannot write " << output << "\n";
    return 1;
  }
  std::cout << "wrote " << output << " (" << dims[0] << " x " << dims[1] << ", N = " << lic->GetOrder()
            << (naive ? ", naive" : "") << ")\n";
  return 0;
}

} // namespace tensorscope::cli
