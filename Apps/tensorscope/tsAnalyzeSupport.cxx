#include "tsAnalyzeSupport.h"

#include "tsProgressBar.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkXMLDataObjectWriter.h"
#include "vtkXMLMultiBlockDataWriter.h"
#include "vtkXMLPartitionedDataSetCollectionWriter.h"
#include "vtkXMLPartitionedDataSetWriter.h"
#include "vtkXMLWriterBase.h"

#include <filesystem>
#include <sstream>

namespace tensorscope::cli
{
namespace
{
namespace fs = std::filesystem;

/// A copy of @p tree without its empty branches (children that hold no data
/// set at all). VTK 9.2's vtkXMLMultiBlockDataWriter fails on a multiblock with
/// an empty child multiblock, which is how vtkExodusIIReader reports absent
/// face, edge and set blocks.
vtkSmartPointer<vtkMultiBlockDataSet> PruneEmptyBranches(vtkMultiBlockDataSet* tree)
{
  auto pruned = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  for (unsigned int i = 0; i < tree->GetNumberOfBlocks(); ++i)
  {
    vtkDataObject* child = tree->GetBlock(i);
    vtkSmartPointer<vtkDataObject> kept = child;
    if (auto* branch = vtkMultiBlockDataSet::SafeDownCast(child))
    {
      auto sub = PruneEmptyBranches(branch);
      kept = sub->GetNumberOfBlocks() > 0 ? sub : nullptr;
    }
    if (!kept)
    {
      continue;
    }
    const unsigned int index = pruned->GetNumberOfBlocks();
    pruned->SetBlock(index, kept);
    if (tree->HasMetaData(i))
    {
      pruned->GetMetaData(index)->Copy(tree->GetMetaData(i));
    }
  }
  return pruned;
}

/// XML writer for @p data's type (nullptr: none).
vtkSmartPointer<vtkXMLWriterBase> MakeWriter(vtkDataObject* data)
{
  if (vtkMultiBlockDataSet::SafeDownCast(data))
  {
    return vtkSmartPointer<vtkXMLMultiBlockDataWriter>::New();
  }
  if (vtkPartitionedDataSetCollection::SafeDownCast(data))
  {
    return vtkSmartPointer<vtkXMLPartitionedDataSetCollectionWriter>::New();
  }
  if (vtkPartitionedDataSet::SafeDownCast(data))
  {
    return vtkSmartPointer<vtkXMLPartitionedDataSetWriter>::New();
  }
  return vtk::TakeSmartPointer(vtkXMLDataObjectWriter::NewWriter(data->GetDataObjectType()));
}

} // namespace

ErrorCollector::ErrorCollector()
{
  this->Callback->SetClientData(this);
  this->Callback->SetCallback([](vtkObject*, unsigned long, void* self, void* message) {
    static_cast<ErrorCollector*>(self)->Messages.emplace_back(
      message ? static_cast<const char*>(message) : "unknown error");
  });
}

void ErrorCollector::Watch(vtkObject* object)
{
  object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
}

std::string ErrorCollector::Text() const
{
  std::string text;
  for (const auto& m : this->Messages)
  {
    // Drop VTK's "ERROR: In file, line ... vtkClass (0x...): " prefix.
    std::string line = m;
    const auto pos = line.find("): ");
    if (line.rfind("ERROR:", 0) == 0 && pos != std::string::npos)
    {
      line = line.substr(pos + 3);
    }
    while (!line.empty() && (line.back() == '\n' || line.back() == ' '))
    {
      line.pop_back();
    }
    text += (text.empty() ? "" : "\n  ") + line;
  }
  return text;
}

/// Calls @p f on every non-empty leaf data set of @p data.
void ForEachDataSet(vtkDataObject* data, const std::function<void(vtkDataSet*)>& f)
{
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(data))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it =
      vtk::TakeSmartPointer(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (auto* ds = vtkDataSet::SafeDownCast(it->GetCurrentDataObject()))
      {
        if (ds->GetNumberOfPoints() > 0)
        {
          f(ds);
        }
      }
    }
  }
  else if (auto* ds = vtkDataSet::SafeDownCast(data))
  {
    f(ds);
  }
}

vtkDataSet* FirstDataSet(vtkDataObject* data)
{
  vtkDataSet* first = nullptr;
  ForEachDataSet(data, [&](vtkDataSet* ds) {
    if (!first)
    {
      first = ds;
    }
  });
  return first;
}

std::string ListArrays(vtkDataSet* ds)
{
  std::ostringstream s;
  auto list = [&](vtkDataSetAttributes* attributes, const char* where) {
    for (int i = 0; i < attributes->GetNumberOfArrays(); ++i)
    {
      vtkDataArray* a = attributes->GetArray(i);
      if (a && a->GetName())
      {
        s << (s.tellp() > 0 ? ", " : "") << a->GetName() << " (" << where << ", "
          << a->GetNumberOfComponents() << ")";
      }
    }
  };
  list(ds->GetPointData(), "point");
  list(ds->GetCellData(), "cell");
  return s.tellp() > 0 ? s.str() : "none";
}

/// Finds the array to analyze; an empty Name plus @p error on failure.
ArrayChoice ChooseArray(vtkDataSet* ds, const std::string& requested, std::string& error)
{
  ArrayChoice choice;
  auto take = [&](vtkDataArray* a, int association) {
    choice.Name = a->GetName() ? a->GetName() : "";
    choice.Association = association;
    choice.Components = a->GetNumberOfComponents();
  };
  if (!requested.empty())
  {
    if (vtkDataArray* a = ds->GetPointData()->GetArray(requested.c_str()))
    {
      take(a, vtkDataObject::FIELD_ASSOCIATION_POINTS);
    }
    else if (vtkDataArray* c = ds->GetCellData()->GetArray(requested.c_str()))
    {
      take(c, vtkDataObject::FIELD_ASSOCIATION_CELLS);
    }
    else
    {
      error = "no point or cell array named '" + requested + "'; arrays: " + ListArrays(ds);
      return {};
    }
  }
  else
  {
    // Active vectors, then any 3-component array, then any tensor array.
    vtkDataArray* vectors = ds->GetPointData()->GetVectors();
    if (vectors && vectors->GetName())
    {
      take(vectors, vtkDataObject::FIELD_ASSOCIATION_POINTS);
    }
    for (int wanted : { 3, 9, 6 })
    {
      for (auto association :
        { vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataObject::FIELD_ASSOCIATION_CELLS })
      {
        vtkDataSetAttributes* attributes = association == vtkDataObject::FIELD_ASSOCIATION_POINTS
          ? static_cast<vtkDataSetAttributes*>(ds->GetPointData())
          : static_cast<vtkDataSetAttributes*>(ds->GetCellData());
        for (int i = 0; i < attributes->GetNumberOfArrays() && choice.Name.empty(); ++i)
        {
          vtkDataArray* a = attributes->GetArray(i);
          if (a && a->GetName() && a->GetNumberOfComponents() == wanted)
          {
            take(a, association);
          }
        }
      }
    }
    if (choice.Name.empty())
    {
      error = "no velocity (3-component) or tensor (6/9-component) array found; arrays: " +
        ListArrays(ds) + ". Choose one with --array NAME";
      return {};
    }
  }
  if (choice.Components != 3 && choice.Components != 6 && choice.Components != 9)
  {
    std::ostringstream s;
    s << "array '" << choice.Name << "' has " << choice.Components
      << " components; expected 3 (a velocity) or 6/9 (a tensor)";
    error = s.str();
    return {};
  }
  return choice;
}

bool OutputBudget::Reserve(double estimate, const std::string& what)
{
  if (this->Limit > 0.0 && this->Written + this->Reserved + estimate > this->Limit)
  {
    std::ostringstream s;
    s << what << " (about " << static_cast<long long>(estimate / 1e6 + 0.5) << " MB)";
    this->Skips.push_back(s.str());
    return false;
  }
  this->Reserved += estimate;
  return true;
}

void OutputBudget::Commit(double estimate, double actual)
{
  this->Reserved -= estimate;
  this->Written += actual;
}

std::string WriteXML(vtkDataObject* data, const std::string& directory, const std::string& stem,
  ErrorCollector& errors, ProgressBar& progress, OutputBudget& budget, std::string& error)
{
  error.clear();
  vtkSmartPointer<vtkXMLWriterBase> writer = MakeWriter(data);
  if (!writer)
  {
    error = std::string("no XML writer for ") + data->GetClassName();
    return {};
  }
  const std::string name = stem + "." + writer->GetDefaultFileExtension();
  const std::string file = (fs::path(directory) / name).string();
  // At most 4/3 of the data (base64 of the uncompressed arrays) plus the XML.
  const double estimate = 4.0 / 3.0 * 1024.0 * double(data->GetActualMemorySize()) + 65536.0;
  if (!budget.Reserve(estimate, name))
  {
    return {};
  }
  vtkSmartPointer<vtkDataObject> toWrite = data;
  if (auto* tree = vtkMultiBlockDataSet::SafeDownCast(data))
  {
    toWrite = PruneEmptyBranches(tree);
  }
  writer->SetInputDataObject(toWrite);
  writer->SetFileName(file.c_str());
  // Inline (not appended) data: Debian 12's expat security update breaks VTK 9.2's
  // reading of appended XML data, so files written that way would not load.
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToZLib();
  errors.Watch(writer);
  progress.Watch(writer, "writing " + stem);
  const bool written = writer->Write() != 0;
  progress.Done();
  // A multiblock's pieces sit in a folder beside its .vtm.
  double actual = 0.0;
  std::error_code ec;
  for (const fs::path& p : { fs::path(file), fs::path(directory) / stem })
  {
    if (fs::is_regular_file(p, ec))
    {
      actual += double(fs::file_size(p, ec));
    }
    else if (fs::is_directory(p, ec))
    {
      for (const auto& entry : fs::recursive_directory_iterator(p, ec))
      {
        actual += entry.is_regular_file(ec) ? double(entry.file_size(ec)) : 0.0;
      }
    }
  }
  budget.Commit(estimate, actual);
  if (!errors.Empty() || !written)
  {
    error = "cannot write '" + file + "': " + errors.Text();
    return {};
  }
  return file;
}

} // namespace tensorscope::cli
