#include "tsReaders.h"

#include "vtkAlgorithm.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkExodusIIReader.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkGenericEnSightReader.h"
#include "vtkImageData.h"
#include "vtkImageReader.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockPLOT3DReader.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkXMLGenericDataObjectReader.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace tensorscope::cli
{
namespace
{
namespace fs = std::filesystem;

/// vtkMultiBlockPLOT3DReader that computes the velocity (function 200,
/// momentum / density, point array "Velocity") and makes it the active
/// vectors of every block: the plain reader leaves "Momentum" active, which
/// the automatic array choice would analyze instead.
class tsPLOT3DVelocityReader : public vtkMultiBlockPLOT3DReader
{
public:
  static tsPLOT3DVelocityReader* New();
  vtkTypeMacro(tsPLOT3DVelocityReader, vtkMultiBlockPLOT3DReader);

  vtkTypeBool ProcessRequest(
    vtkInformation* request, vtkInformationVector** in, vtkInformationVector* out) override
  {
    const vtkTypeBool ok = this->Superclass::ProcessRequest(request, in, out);
    auto* tree = ok && request->Has(vtkDemandDrivenPipeline::REQUEST_DATA())
      ? vtkCompositeDataSet::GetData(out, 0)
      : nullptr;
    if (tree)
    {
      vtkSmartPointer<vtkCompositeDataIterator> it = vtk::TakeSmartPointer(tree->NewIterator());
      for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
      {
        if (auto* block = vtkDataSet::SafeDownCast(it->GetCurrentDataObject()))
        {
          if (block->GetPointData()->GetArray("Velocity"))
          {
            block->GetPointData()->SetActiveVectors("Velocity");
          }
        }
      }
    }
    return ok;
  }

protected:
  tsPLOT3DVelocityReader() { this->AddFunction(200); } // velocity
  ~tsPLOT3DVelocityReader() override = default;

private:
  tsPLOT3DVelocityReader(const tsPLOT3DVelocityReader&) = delete;
  void operator=(const tsPLOT3DVelocityReader&) = delete;
};
vtkStandardNewMacro(tsPLOT3DVelocityReader);

/// vtkImageReader whose point array is named ArrayName (the plain reader
/// calls it "ImageFile").
class tsRawVolumeReader : public vtkImageReader
{
public:
  static tsRawVolumeReader* New();
  vtkTypeMacro(tsRawVolumeReader, vtkImageReader);
  std::string ArrayName = "Scalars";

protected:
  tsRawVolumeReader() = default;
  ~tsRawVolumeReader() override = default;
  void ExecuteDataWithInformation(vtkDataObject* output, vtkInformation* outInfo) override
  {
    this->Superclass::ExecuteDataWithInformation(output, outInfo);
    auto* image = vtkImageData::SafeDownCast(output);
    if (vtkDataArray* values = image ? image->GetPointData()->GetScalars() : nullptr)
    {
      values->SetName(this->ArrayName.c_str());
    }
  }

private:
  tsRawVolumeReader(const tsRawVolumeReader&) = delete;
  void operator=(const tsRawVolumeReader&) = delete;
};
vtkStandardNewMacro(tsRawVolumeReader);

struct RawType
{
  const char* Name;
  int VTKType;
  int Size;
};
constexpr RawType RawTypes[] = { { "float32", VTK_FLOAT, 4 }, { "float64", VTK_DOUBLE, 8 },
  { "int8", VTK_SIGNED_CHAR, 1 }, { "uint8", VTK_UNSIGNED_CHAR, 1 }, { "int16", VTK_SHORT, 2 },
  { "uint16", VTK_UNSIGNED_SHORT, 2 }, { "int32", VTK_INT, 4 }, { "uint32", VTK_UNSIGNED_INT, 4 } };

const RawType* FindRawType(const std::string& name)
{
  for (const RawType& t : RawTypes)
  {
    if (name == t.Name)
    {
      return &t;
    }
  }
  return nullptr;
}

/// The first @p n bytes of @p file (fewer when it is shorter).
std::string FirstBytes(const std::string& file, std::size_t n)
{
  std::ifstream in(file, std::ios::binary);
  std::string bytes(n, '\0');
  in.read(&bytes[0], static_cast<std::streamsize>(n));
  bytes.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  return bytes;
}

/// netCDF (classic or 64-bit offset) or HDF5: what Exodus II files are.
bool IsNetCDFOrHDF5(const std::string& file)
{
  const std::string head = FirstBytes(file, 8);
  return head.rfind("CDF", 0) == 0 || head.rfind("\x89HDF\r\n\x1a\n", 0) == 0;
}

/// Text only (digits, signs, letters of exponents, white space).
bool IsText(const std::string& file)
{
  const std::string head = FirstBytes(file, 4096);
  return !head.empty() && std::all_of(head.begin(), head.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return std::isprint(u) || std::isspace(u);
  });
}

vtkSmartPointer<vtkAlgorithm> MakePLOT3DReader(
  const std::string& grid, const std::string& solution, std::string& problem)
{
  if (!std::ifstream(solution, std::ios::binary))
  {
    problem = "cannot open PLOT3D solution (q) file '" + solution + "'";
    return nullptr;
  }
  for (const std::string* file : { &grid, &solution })
  {
    std::error_code ec;
    if (fs::file_size(*file, ec) == 0 && !ec)
    {
      problem = "PLOT3D " + std::string(file == &grid ? "grid" : "solution (q)") + " file '" +
        *file + "' is empty";
      return nullptr;
    }
  }
  auto r = vtkSmartPointer<tsPLOT3DVelocityReader>::New();
  r->SetXYZFileName(grid.c_str());
  r->SetQFileName(solution.c_str());
  r->MultiGridOff();
  if (IsText(grid))
  {
    // VTK detects the format of binary files only: ASCII files are read as
    // one 3D grid without blanking, into double precision (no digit lost).
    r->BinaryFileOff();
    r->DoublePrecisionOn();
    r->AutoDetectFormatOff();
    r->IBlankingOff();
    r->TwoDimensionalGeometryOff();
  }
  else
  {
    r->BinaryFileOn();
    r->AutoDetectFormatOn();
  }
  return r;
}

vtkSmartPointer<vtkAlgorithm> MakeRawReader(const AnalyzeOptions& o, std::string& problem)
{
  const RawType* type = FindRawType(o.RawType);
  if (!type)
  {
    problem = "unknown raw value type '" + o.RawType + "' (" + RawTypeNames() + ")";
    return nullptr;
  }
  std::uintmax_t expected = static_cast<std::uintmax_t>(o.RawHeader);
  std::uintmax_t values = static_cast<std::uintmax_t>(o.RawComponents);
  for (int d : o.RawDims)
  {
    values *= static_cast<std::uintmax_t>(d);
  }
  expected += values * static_cast<std::uintmax_t>(type->Size);
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(o.Input, ec);
  if (ec)
  {
    problem = "cannot read the size of raw volume '" + o.Input + "': " + ec.message();
    return nullptr;
  }
  if (size != expected)
  {
    std::ostringstream s;
    s << "raw volume '" << o.Input << "' has " << size << " bytes, but --raw-dims "
      << o.RawDims[0] << "," << o.RawDims[1] << "," << o.RawDims[2] << " with "
      << o.RawComponents << " " << type->Name << " value(s) per point after a " << o.RawHeader
      << "-byte header need " << expected << " bytes (header + NX*NY*NZ*C*" << type->Size << ")";
    problem = s.str();
    return nullptr;
  }
  auto r = vtkSmartPointer<tsRawVolumeReader>::New();
  r->SetFileName(o.Input.c_str());
  r->SetFileDimensionality(3);
  r->SetDataScalarType(type->VTKType);
  r->SetNumberOfScalarComponents(o.RawComponents);
  r->SetDataExtent(0, o.RawDims[0] - 1, 0, o.RawDims[1] - 1, 0, o.RawDims[2] - 1);
  r->SetDataSpacing(o.RawSpacing[0], o.RawSpacing[1], o.RawSpacing[2]);
  r->SetDataOrigin(o.RawOrigin[0], o.RawOrigin[1], o.RawOrigin[2]);
  r->SetHeaderSize(static_cast<unsigned long>(o.RawHeader));
  r->FileLowerLeftOn(); // rows in file order (the default flips y)
  if (o.RawBigEndian)
  {
    r->SetDataByteOrderToBigEndian();
  }
  else
  {
    r->SetDataByteOrderToLittleEndian();
  }
  r->ArrayName = o.RawComponents == 3 ? "Velocity"
    : o.RawComponents == 6 || o.RawComponents == 9 ? "Tensor"
                                                   : "Scalars";
  return r;
}

} // namespace

int RawTypeSize(const std::string& type)
{
  const RawType* t = FindRawType(type);
  return t ? t->Size : 0;
}

std::string RawTypeNames()
{
  std::string names;
  for (const RawType& t : RawTypes)
  {
    names += (names.empty() ? "" : ", ") + std::string(t.Name);
  }
  return names;
}

vtkSmartPointer<vtkAlgorithm> MakeReader(const AnalyzeOptions& o, std::string& problem)
{
  const std::string& file = o.Input;
  if (o.RawDims[0] > 0)
  {
    return MakeRawReader(o, problem);
  }
  if (!o.Plot3DQ.empty())
  {
    return MakePLOT3DReader(file, o.Plot3DQ, problem);
  }
  std::string ext = fs::path(file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  if (ext == ".vtk")
  {
    auto r = vtkSmartPointer<vtkGenericDataObjectReader>::New();
    r->SetFileName(file.c_str());
    r->ReadAllScalarsOn();
    r->ReadAllVectorsOn();
    r->ReadAllTensorsOn();
    r->ReadAllFieldsOn();
    return r;
  }
  if (ext == ".ex2" || ext == ".exo" || ext == ".e" || ext == ".exii" ||
    (ext == ".g" && IsNetCDFOrHDF5(file)))
  {
    auto r = vtkSmartPointer<vtkExodusIIReader>::New();
    r->SetFileName(file.c_str());
    r->UpdateInformation();
    r->SetAllArrayStatus(vtkExodusIIReader::NODAL, 1);
    r->SetAllArrayStatus(vtkExodusIIReader::ELEM_BLOCK, 1);
    return r;
  }
  if (ext.size() >= 3 && (ext.rfind(".vt", 0) == 0 || ext.rfind(".pvt", 0) == 0))
  {
    auto r = vtkSmartPointer<vtkXMLGenericDataObjectReader>::New();
    r->SetFileName(file.c_str());
    return r;
  }
  if (ext == ".case")
  {
    auto r = vtkSmartPointer<vtkGenericEnSightReader>::New();
    r->SetCaseFileName(file.c_str());
    r->ReadAllVariablesOn(); // every point and cell array
    return r;
  }
  if (ext == ".xyz" || ext == ".x" || ext == ".g" || ext == ".p3d")
  {
    problem = "'" + file + "' is a PLOT3D grid: give its solution with --plot3d-q FILE";
    return nullptr;
  }
  if (ext == ".q")
  {
    problem = "'" + file +
      "' looks like a PLOT3D solution (q) file: give the grid too, --input GRID --plot3d-q " +
      file;
    return nullptr;
  }
  if (ext == ".raw")
  {
    problem =
      "'" + file + "' is a raw volume: describe it with --raw-dims NX,NY,NZ and --raw-type TYPE";
    return nullptr;
  }
  problem = "unsupported file format '" + file +
    "' (XML .vt?/.pvt?, legacy .vtk, Exodus II .ex2/.exo/.e/.g, EnSight .case, PLOT3D "
    ".xyz/.x/.g/.p3d or any grid with --plot3d-q, raw volumes with --raw-dims; see docs/cli.md)";
  return nullptr;
}

} // namespace tensorscope::cli
