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
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockPLOT3DReader.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkXMLGenericDataObjectReader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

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

} // namespace

vtkSmartPointer<vtkAlgorithm> MakeReader(const AnalyzeOptions& o, std::string& problem)
{
  const std::string& file = o.Input;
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
  problem = "unsupported file format '" + file +
    "' (XML .vt?/.pvt?, legacy .vtk, Exodus II .ex2/.exo/.e/.g, EnSight .case, PLOT3D "
    ".xyz/.x/.g/.p3d or any grid with --plot3d-q)";
  return nullptr;
}

} // namespace tensorscope::cli
