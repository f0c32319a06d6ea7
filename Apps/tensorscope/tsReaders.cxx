#include "tsReaders.h"

#include "vtkAlgorithm.h"
#include "vtkExodusIIReader.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkXMLGenericDataObjectReader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace tensorscope::cli
{
namespace
{
namespace fs = std::filesystem;
} // namespace

vtkSmartPointer<vtkAlgorithm> MakeReader(const AnalyzeOptions& o, std::string& problem)
{
  const std::string& file = o.Input;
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
  if (ext == ".ex2" || ext == ".exo" || ext == ".e" || ext == ".g" || ext == ".exii")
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
  problem = "unsupported file format '" + file +
    "' (XML .vt?/.pvt?, legacy .vtk and Exodus II .ex2/.exo/.e are read)";
  return nullptr;
}

} // namespace tensorscope::cli
