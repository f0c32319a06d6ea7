#include "vtkTracelessSuperquadricGlyphs.h"

#include "tsFilterSupport.h"
#include "tsGlyphSettings.h"
#include "tsTensorGlyphs.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSignedCharArray.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

vtkStandardNewMacro(vtkTracelessSuperquadricGlyphs);

namespace ts = tensorscope;

//------------------------------------------------------------------------------
vtkTracelessSuperquadricGlyphs::vtkTracelessSuperquadricGlyphs()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::TENSORS);
}

//------------------------------------------------------------------------------
void vtkTracelessSuperquadricGlyphs::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  static const char* types[] = { "TracelessSuperquadric", "Superquadric", "Ellipsoid", "Box" };
  static const char* modes[] = { "All", "Stride", "Random", "Jittered" };
  os << indent << "GlyphType: " << types[this->GlyphType] << "\n";
  os << indent << "Traceless: " << this->Traceless << "\n";
  os << indent << "ScaleFactor: " << this->ScaleFactor << "\n";
  os << indent << "ScaleByMagnitude: " << this->ScaleByMagnitude << "\n";
  os << indent << "ClampScaling: " << this->ClampScaling << "\n";
  os << indent << "MaxRadius: " << this->MaxRadius << "\n";
  os << indent << "MinimumRadius: " << this->MinimumRadius << "\n";
  os << indent << "ThetaResolution: " << this->ThetaResolution << "\n";
  os << indent << "PhiResolution: " << this->PhiResolution << "\n";
  os << indent << "EdgeSharpness: " << this->EdgeSharpness << "\n";
  os << indent << "Gamma: " << this->Gamma << "\n";
  os << indent << "SamplingMode: " << modes[this->SamplingMode] << "\n";
  os << indent << "Stride: " << this->Stride << "\n";
  os << indent << "MaximumNumberOfGlyphs: " << this->MaximumNumberOfGlyphs << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "ComputeNormals: " << this->ComputeNormals << "\n";
  os << indent << "ColorGlyphs: " << this->ColorGlyphs << "\n";
  os << indent << "Bands: " << this->Bands << "\n";
  os << indent << "BandWidth: " << this->BandWidth << "\n";
  os << indent << "NeutralWidth: " << this->NeutralWidth << "\n";
  os << indent << "LinearColor: " << this->LinearColor[0] << " " << this->LinearColor[1] << " "
     << this->LinearColor[2] << "\n";
  os << indent << "PlanarColor: " << this->PlanarColor[0] << " " << this->PlanarColor[1] << " "
     << this->PlanarColor[2] << "\n";
  os << indent << "NeutralColor: " << this->NeutralColor[0] << " " << this->NeutralColor[1] << " "
     << this->NeutralColor[2] << "\n";
  os << indent << "BodyLightness: " << this->BodyLightness << "\n";
  os << indent << "CopyInvariants: " << this->CopyInvariants << "\n";
  os << indent << "OutputPointsPrecision: " << this->OutputPointsPrecision << "\n";
}

//------------------------------------------------------------------------------
int vtkTracelessSuperquadricGlyphs::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

//------------------------------------------------------------------------------
void vtkTracelessSuperquadricGlyphs::SampleIds(vtkIdType n, std::vector<vtkIdType>& ids) const
{
  ids.clear();
  if (n <= 0)
  {
    return;
  }
  switch (this->SamplingMode)
  {
    case STRIDE:
      for (vtkIdType i = 0; i < n; i += this->Stride)
      {
        ids.push_back(i);
      }
      break;
    case RANDOM:
    {
      const vtkIdType k = std::min(n, this->MaximumNumberOfGlyphs);
      std::mt19937_64 rng(static_cast<std::uint64_t>(this->Seed));
      if (2 * k >= n)
      {
        // Dense: shuffle all ids, keep k.
        ids.resize(n);
        std::iota(ids.begin(), ids.end(), vtkIdType(0));
        std::shuffle(ids.begin(), ids.end(), rng);
        ids.resize(k);
      }
      else
      {
        // Sparse: Floyd's algorithm (k distinct ids in [0, n)).
        std::vector<char> taken(static_cast<std::size_t>(n), 0);
        for (vtkIdType j = n - k; j < n; ++j)
        {
          std::uniform_int_distribution<vtkIdType> pick(0, j);
          vtkIdType t = pick(rng);
          if (taken[t])
          {
            t = j;
          }
          taken[t] = 1;
          ids.push_back(t);
        }
      }
      std::sort(ids.begin(), ids.end());
      break;
    }
    case JITTERED:
    {
      // One random id in each of k consecutive, equally long id ranges.
      const vtkIdType k = std::min(n, this->MaximumNumberOfGlyphs);
      std::mt19937_64 rng(static_cast<std::uint64_t>(this->Seed));
      for (vtkIdType j = 0; j < k; ++j)
      {
        const vtkIdType lo = j * n / k, hi = (j + 1) * n / k - 1;
        std::uniform_int_distribution<vtkIdType> pick(lo, std::max(lo, hi));
        ids.push_back(pick(rng));
      }
      break;
    }
    default:
      ids.resize(n);
      std::iota(ids.begin(), ids.end(), vtkIdType(0));
  }
}

namespace
{
/// Asks Linux for transparent huge pages on a big output array, which is
/// written once: with 4 KiB pages its first-touch page faults took ~20% of
/// the time for GB-sized outputs (and serialise the threads).
void AdviseHugePages(vtkDataArray* a)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const std::uintptr_t bytes =
    static_cast<std::uintptr_t>(a->GetNumberOfValues()) * a->GetDataTypeSize();
  const std::uintptr_t huge = std::uintptr_t(2) << 20;
  if (bytes < 4 * huge)
  {
    return;
  }
  const auto begin = reinterpret_cast<std::uintptr_t>(a->GetVoidPointer(0));
  const std::uintptr_t lo = (begin + huge - 1) & ~(huge - 1);
  const std::uintptr_t hi = (begin + bytes) & ~(huge - 1);
  if (hi > lo)
  {
    madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
  }
#else
  (void)a;
#endif
}

vtkSmartPointer<vtkFloatArray> NewFloats(const char* name, int components, vtkIdType n)
{
  auto a = vtkSmartPointer<vtkFloatArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(n);
  AdviseHugePages(a);
  return a;
}
} // namespace

//------------------------------------------------------------------------------
int vtkTracelessSuperquadricGlyphs::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Input must be a vtkDataSet and output a vtkPolyData.");
    return 0;
  }

  // Validate: a non-empty data set with a 9- or 6-component point tensor array.
  const int allowed[] = { 9, 6, 0 };
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  std::string name;
  vtkDataArray* tensors = ts::ResolveInputArray(this, 0,
    this->GetInputArrayToProcess(0, inputVector, association), input, allowed, association, name);
  std::string problem = ts::CheckNotEmpty(input);
  if (problem.empty())
  {
    problem = ts::CheckArray(tensors, name, ts::AssociationName(association), allowed);
  }
  if (problem.empty() && association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    problem = "the tensor array " + name +
      " is cell data; the glyphs need point data (use vtkCellDataToPointData)";
  }
  if (!problem.empty())
  {
    vtkErrorMacro("Traceless superquadric glyphs: " << problem << ".");
    return 0;
  }

  // Compute: the glyph of every sampled point.
  std::vector<vtkIdType> ids;
  this->SampleIds(input->GetNumberOfPoints(), ids);
  const vtkIdType numberOfSamples = static_cast<vtkIdType>(ids.size());
  const ts::GlyphOptions options = ts::GlyphOptionsOf(this);
  const ts::GlyphPalette palette = ts::GlyphPaletteOf(this);
  const int nc = tensors->GetNumberOfComponents();
  std::vector<ts::GlyphShape> shapes(ids.size());
  std::atomic<vtkIdType> nonFinite(0);
  vtkSMPTools::For(0, numberOfSamples, [&](vtkIdType begin, vtkIdType end) {
    double c[9];
    vtkIdType bad = 0;
    for (vtkIdType k = begin; k < end; ++k)
    {
      tensors->GetTuple(ids[k], c);
      const ts::Matrix3 t = ts::TensorFromComponents(c, nc);
      if (!t.allFinite())
      {
        ++bad;
        continue;
      }
      shapes[k] = ts::ComputeGlyph(t, options);
    }
    nonFinite += bad;
  });
  if (nonFinite > 0)
  {
    vtkWarningMacro("Traceless superquadric glyphs: "
      << nonFinite.load() << " of " << numberOfSamples << " sampled tensors of " << name
      << " are NaN or Inf; they get no glyph.");
  }
  this->UpdateProgress(0.2);

  // Offsets of the drawn glyphs (prefix sum, so the output is independent of threads).
  std::vector<vtkIdType> glyphOf; // index into ids of every drawn glyph
  glyphOf.reserve(ids.size());
  for (vtkIdType k = 0; k < numberOfSamples; ++k)
  {
    if (shapes[k].Valid)
    {
      glyphOf.push_back(k);
    }
  }
  const vtkIdType numberOfGlyphs = static_cast<vtkIdType>(glyphOf.size());
  const ts::GlyphGrid grid = ts::MakeGlyphGrid(this->ThetaResolution, this->PhiResolution);
  const vtkIdType ppg = static_cast<vtkIdType>(grid.Directions.size());
  const vtkIdType tpg = static_cast<vtkIdType>(grid.Triangles.size());
  const vtkIdType numberOfPoints = numberOfGlyphs * ppg;
  const vtkIdType numberOfTriangles = numberOfGlyphs * tpg;

  vtkNew<vtkPoints> points;
  points->SetDataType(
    this->OutputPointsPrecision == DOUBLE_PRECISION ? VTK_DOUBLE : VTK_FLOAT);
  points->SetNumberOfPoints(numberOfPoints);
  auto normals = NewFloats("Normals", 3, this->ComputeNormals ? numberOfPoints : 0);
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("GlyphColors");
  colors->SetNumberOfComponents(3);
  colors->SetNumberOfTuples(this->ColorGlyphs ? numberOfPoints : 0);
  vtkNew<vtkSignedCharArray> bands;
  bands->SetName("GlyphBand");
  bands->SetNumberOfTuples(this->ColorGlyphs ? numberOfPoints : 0);
  const bool copy = this->CopyInvariants;
  const vtkIdType ni = copy ? numberOfPoints : 0;
  vtkNew<vtkIdTypeArray> inputIds;
  inputIds->SetName("InputPointId");
  inputIds->SetNumberOfTuples(ni);
  auto trace = NewFloats("Trace", 1, ni);
  auto magnitude = NewFloats("Magnitude", 1, ni);
  auto deviatorMagnitude = NewFloats("DeviatorMagnitude", 1, ni);
  auto mode = NewFloats("Mode", 1, ni);
  auto luneTheta = NewFloats("LuneTheta", 1, ni);
  auto lunePhi = NewFloats("LunePhi", 1, ni);
  vtkNew<vtkSignedCharArray> tensorClass;
  tensorClass->SetName("TensorClass");
  tensorClass->SetNumberOfTuples(ni);

  // Triangles: 32-bit connectivity when the ids fit (half the memory).
  const bool use64 = numberOfPoints > VTK_TYPE_INT32_MAX || 3 * numberOfTriangles > VTK_TYPE_INT32_MAX;
  vtkSmartPointer<vtkDataArray> offsets, connectivity;
  if (use64)
  {
    offsets = vtkSmartPointer<vtkTypeInt64Array>::New();
    connectivity = vtkSmartPointer<vtkTypeInt64Array>::New();
  }
  else
  {
    offsets = vtkSmartPointer<vtkTypeInt32Array>::New();
    connectivity = vtkSmartPointer<vtkTypeInt32Array>::New();
  }
  offsets->SetNumberOfTuples(numberOfTriangles + 1);
  connectivity->SetNumberOfTuples(3 * numberOfTriangles);
  for (vtkDataArray* a : { points->GetData(), static_cast<vtkDataArray*>(colors.Get()),
         static_cast<vtkDataArray*>(bands.Get()), static_cast<vtkDataArray*>(inputIds.Get()),
         static_cast<vtkDataArray*>(tensorClass.Get()), offsets.Get(), connectivity.Get() })
  {
    AdviseHugePages(a);
  }
  vtkTypeInt32* off32 = use64 ? nullptr : vtkTypeInt32Array::SafeDownCast(offsets)->GetPointer(0);
  vtkTypeInt32* con32 =
    use64 ? nullptr : vtkTypeInt32Array::SafeDownCast(connectivity)->GetPointer(0);
  vtkTypeInt64* off64 = use64 ? vtkTypeInt64Array::SafeDownCast(offsets)->GetPointer(0) : nullptr;
  vtkTypeInt64* con64 =
    use64 ? vtkTypeInt64Array::SafeDownCast(connectivity)->GetPointer(0) : nullptr;
  float* pf = points->GetDataType() == VTK_FLOAT
    ? static_cast<float*>(points->GetData()->GetVoidPointer(0))
    : nullptr;
  double* pdbl = pf ? nullptr : static_cast<double*>(points->GetData()->GetVoidPointer(0));

  const bool doNormals = this->ComputeNormals;
  const bool doColors = this->ColorGlyphs;
  const double bandWidth = options.BandWidth;
  const vtkIdType chunk = std::max<vtkIdType>(numberOfGlyphs / 20, 1024);
  for (vtkIdType start = 0; start < numberOfGlyphs; start += chunk)
  {
    const vtkIdType stop = std::min(numberOfGlyphs, start + chunk);
    vtkSMPTools::For(start, stop, [&](vtkIdType begin, vtkIdType end) {
      double center[3];
      const std::size_t nu = grid.Unique.size();
      std::vector<ts::Vector3> uq(nu), un(nu);
      std::vector<std::array<unsigned char, 3>> ucolor(nu);
      std::vector<signed char> uband(nu);
      for (vtkIdType gi = begin; gi < end; ++gi)
      {
        const vtkIdType k = glyphOf[gi];
        const ts::GlyphShape& g = shapes[k];
        input->GetPoint(ids[k], center);
        const ts::Vector3 c(center[0], center[1], center[2]);
        const vtkIdType base = gi * ppg;
        // The distinct |directions| first (octant symmetry of the glyph):
        // scaled local point, unit local-frame normal direction, band, color.
        for (std::size_t u = 0; u < nu; ++u)
        {
          const ts::Vector3 q = ts::SuperquadricPoint(grid.Unique[u], g.Alpha, g.Beta);
          uq[u] = q.cwiseProduct(g.Radii);
          if (doNormals)
          {
            const ts::Vector3 n =
              ts::SuperquadricGradient(q, g.Alpha, g.Beta).cwiseQuotient(g.Radii);
            const double len = n.norm();
            un[u] = len > 0.0 ? ts::Vector3(n / len) : ts::Vector3::UnitZ();
          }
          if (doColors)
          {
            const int band = ts::GlyphBand(g, q, bandWidth);
            const ts::Vector3 rgb = ts::GlyphPointColor(g, palette, band);
            for (int j = 0; j < 3; ++j)
            {
              ucolor[u][j] =
                static_cast<unsigned char>(std::lround(255.0 * std::clamp(rgb[j], 0.0, 1.0)));
            }
            uband[u] = static_cast<signed char>(band);
          }
        }
        for (vtkIdType v = 0; v < ppg; ++v)
        {
          const int u = grid.Canonical[v];
          const ts::Vector3& sign = grid.Signs[v];
          const ts::Vector3 p = c + g.Frame * sign.cwiseProduct(uq[u]);
          if (pf)
          {
            float* out = pf + 3 * (base + v);
            out[0] = float(p[0]);
            out[1] = float(p[1]);
            out[2] = float(p[2]);
          }
          else
          {
            std::copy_n(p.data(), 3, pdbl + 3 * (base + v));
          }
          if (doNormals)
          {
            const ts::Vector3 n = g.Frame * sign.cwiseProduct(un[u]);
            float* out = normals->GetPointer(3 * (base + v));
            out[0] = float(n[0]);
            out[1] = float(n[1]);
            out[2] = float(n[2]);
          }
          if (doColors)
          {
            std::copy_n(ucolor[u].data(), 3, colors->GetPointer(3 * (base + v)));
            bands->SetValue(base + v, uband[u]);
          }
        }
        if (copy)
        {
          const ts::TensorInvariants& inv = g.Invariants;
          for (vtkIdType v = base; v < base + ppg; ++v)
          {
            inputIds->SetValue(v, ids[k]);
            trace->SetValue(v, float(inv.Trace));
            magnitude->SetValue(v, float(inv.Magnitude));
            deviatorMagnitude->SetValue(v, float(inv.DeviatorMagnitude));
            mode->SetValue(v, float(inv.Mode));
            luneTheta->SetValue(v, float(inv.LuneTheta));
            lunePhi->SetValue(v, float(inv.LunePhi));
            tensorClass->SetValue(v, static_cast<signed char>(inv.Class));
          }
        }
        const vtkIdType tbase = gi * tpg;
        for (vtkIdType t = 0; t < tpg; ++t)
        {
          const auto& tri = grid.Triangles[t];
          const vtkIdType o = 3 * (tbase + t);
          if (use64)
          {
            off64[tbase + t] = o;
            for (int j = 0; j < 3; ++j)
            {
              con64[o + j] = base + tri[j];
            }
          }
          else
          {
            off32[tbase + t] = static_cast<vtkTypeInt32>(o);
            for (int j = 0; j < 3; ++j)
            {
              con32[o + j] = static_cast<vtkTypeInt32>(base + tri[j]);
            }
          }
        }
      }
    });
    this->UpdateProgress(0.2 + 0.8 * double(stop) / double(numberOfGlyphs));
    if (this->CheckAbort())
    {
      return 1; // aborted: leave the output empty
    }
  }
  if (use64)
  {
    off64[numberOfTriangles] = 3 * numberOfTriangles;
  }
  else
  {
    off32[numberOfTriangles] = static_cast<vtkTypeInt32>(3 * numberOfTriangles);
  }

  // Output.
  output->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  output->SetPolys(polys);
  vtkPointData* pd = output->GetPointData();
  if (doNormals)
  {
    pd->SetNormals(normals);
  }
  if (doColors)
  {
    pd->SetScalars(colors);
    pd->AddArray(bands);
  }
  if (copy)
  {
    const std::initializer_list<vtkDataArray*> arrays = { inputIds.Get(), trace.Get(),
      magnitude.Get(), deviatorMagnitude.Get(), mode.Get(), luneTheta.Get(), lunePhi.Get(),
      tensorClass.Get() };
    for (vtkDataArray* a : arrays)
    {
      pd->AddArray(a);
    }
  }
  vtkNew<vtkIntArray> skipped;
  skipped->SetName("SkippedGlyphs");
  skipped->InsertNextValue(static_cast<int>(numberOfSamples - numberOfGlyphs));
  output->GetFieldData()->AddArray(skipped);
  return 1;
}
