#include "tsAnalyzeJob.h"

#include "tsPicture.h"
#include "tsProgressBar.h"
#include "tsReaders.h"

#include "vtkABCFlowSource.h"
#include "vtkBenardConvectionSource.h"
#include "vtkDegenerateCurves.h"
#include "vtkNeutralSurface.h"
#include "vtkTracelessSurface.h"
#include "vtkTriangle.h"
#include "vtkCallbackCommand.h"
#include "vtkHyperstreamlines.h"
#include "vtkTracelessSuperquadricGlyphs.h"
#include "vtkCompositeDataProbeFilter.h"
#include "vtkPlaneSource.h"
#include "vtkRateOfStrainTensor.h"
#include "vtkSullivanVortexSource.h"
#include "vtkTensorInvariants.h"
#include "vtkTornadoSource.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkCellType.h"
#include "vtkUnstructuredGrid.h"
#include "vtkIdList.h"
#include "vtkCompositeDataIterator.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkPolyData.h"
#include "vtkDataSet.h"
#include "vtkExodusIIReader.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkXMLDataObjectWriter.h"
#include "vtkXMLMultiBlockDataWriter.h"
#include "vtkXMLPartitionedDataSetCollectionWriter.h"
#include "vtkXMLPartitionedDataSetWriter.h"
#include "vtkXMLGenericDataObjectReader.h"
#include "vtkXMLWriterBase.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <vector>

namespace tensorscope::cli
{
namespace
{
namespace fs = std::filesystem;

/// Collects the ErrorEvents of the algorithms it watches (instead of VTK's
/// output window) so that the program reports them in its own words.
class ErrorCollector
{
public:
  ErrorCollector()
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback([](vtkObject*, unsigned long, void* self, void* message) {
      static_cast<ErrorCollector*>(self)->Messages.emplace_back(
        message ? static_cast<const char*>(message) : "unknown error");
    });
  }
  void Watch(vtkObject* object) { object->AddObserver(vtkCommand::ErrorEvent, this->Callback); }
  bool Empty() const { return this->Messages.empty(); }
  std::string Text() const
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

private:
  vtkNew<vtkCallbackCommand> Callback;
  std::vector<std::string> Messages;
};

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

struct ArrayChoice
{
  std::string Name;
  int Association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  int Components = 0;
};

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

/// Writes @p data as XML (inline binary, see below) to DIR/stem.<ext>;
/// returns the file name, or an empty string (and @p error) on failure.
std::string WriteXML(vtkDataObject* data, const std::string& directory, const std::string& stem,
  ErrorCollector& errors, ProgressBar& progress, std::string& error)
{
  vtkSmartPointer<vtkXMLWriterBase> writer = MakeWriter(data);
  if (!writer)
  {
    error = std::string("no XML writer for ") + data->GetClassName();
    return {};
  }
  const std::string file =
    (fs::path(directory) / (stem + "." + writer->GetDefaultFileExtension())).string();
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
  if (!errors.Empty() || !written)
  {
    error = "cannot write '" + file + "': " + errors.Text();
    return {};
  }
  return file;
}

/// Triangles and area of a surface (vtkNeutralSurface/vtkTracelessSurface output), over all blocks.
std::string SummarizeSurface(vtkDataObject* surface)
{
  vtkIdType triangles = 0;
  double area = 0.0;
  ForEachDataSet(surface, [&](vtkDataSet* ds) {
    auto* poly = vtkPolyData::SafeDownCast(ds);
    if (!poly || !poly->GetPolys())
    {
      return;
    }
    vtkIdType n;
    const vtkIdType* ids;
    double p[3][3];
    vtkCellArray* polys = poly->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
    {
      if (n != 3)
      {
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        poly->GetPoint(ids[k], p[k]);
      }
      area += vtkTriangle::TriangleArea(p[0], p[1], p[2]);
      ++triangles;
    }
  });
  std::ostringstream s;
  s << triangles << " triangles, area " << area;
  return s.str();
}

/// Per-type counts of the degenerate curves, over all blocks.
std::string SummarizeCurves(vtkDataObject* curves, vtkDataObject* transitions)
{
  int count[2] = { 0, 0 }, closed = 0, linked = 0;
  vtkIdType transitionCount = 0;
  double length = 0.0;
  std::ostringstream list;
  int listed = 0;
  ForEachDataSet(curves, [&](vtkDataSet* poly) {
    vtkCellData* cd = poly->GetCellData();
    vtkDataArray* lp = cd->GetArray("LinearPlanar");
    vtkDataArray* isClosed = cd->GetArray("Closed");
    vtkDataArray* len = cd->GetArray("Length");
    vtkDataArray* tp = cd->GetArray("NumberOfTransitionPoints");
    vtkDataArray* winding = cd->GetArray("Winding");
    if (!lp || !isClosed || !len || !tp || !winding)
    {
      return;
    }
    for (vtkIdType c = 0; c < poly->GetNumberOfCells(); ++c)
    {
      const int planar = static_cast<int>(lp->GetComponent(c, 0));
      count[planar ? 1 : 0]++;
      closed += static_cast<int>(isClosed->GetComponent(c, 0));
      linked += winding->GetComponent(c, 0) != 0 ? 1 : 0;
      length += len->GetComponent(c, 0);
      if (listed < 12)
      {
        char line[160];
        std::snprintf(line, sizeof line,
          "  curve %3lld: %-7s %-6s length %9.4g, %d transition point(s), winding %+d\n",
          static_cast<long long>(c), planar ? "planar" : "linear",
          isClosed->GetComponent(c, 0) ? "loop" : "open", len->GetComponent(c, 0),
          static_cast<int>(tp->GetComponent(c, 0)),
          static_cast<int>(winding->GetComponent(c, 0)));
        list << line;
        ++listed;
      }
    }
  });
  ForEachDataSet(transitions, [&](vtkDataSet* poly) { transitionCount += poly->GetNumberOfPoints(); });
  double tets = 0.0, triple = 0.0, joined = 0.0, dangling = 0.0, tripleEnds = 0.0, nearBoundary = 0.0;
  ForEachDataSet(curves, [&](vtkDataSet* poly) {
    auto value = [&](const char* name) {
      vtkDataArray* a = poly->GetFieldData()->GetArray(name);
      return a ? a->GetComponent(0, 0) : 0.0;
    };
    tets += value("Tetrahedra");
    triple += value("TripleDegenerateTetrahedra");
    joined += value("JoinedGaps");
    dangling += value("DanglingEnds");
    tripleEnds += value("TripleDegenerateEnds");
    nearBoundary += value("NearBoundaryEnds");
  });
  std::ostringstream s;
  if (triple > 0.0)
  {
    char line[160];
    std::snprintf(line, sizeof line,
      "nearly isotropic:    %.0f of %.0f tetrahedra (%.1f%%), not searched for curves\n", triple,
      tets, tets > 0.0 ? 100.0 * triple / tets : 0.0);
    s << line;
  }
  s << "degenerate curves:   " << count[0] + count[1] << " (" << count[0] << " linear, " << count[1]
    << " planar; " << closed << " closed, " << linked << " with nonzero winding), total length "
    << length << "\n";
  s << "transition points:   " << transitionCount << "\n";
  s << "curve gaps joined:   " << joined << " (ends left inside the domain: " << dangling
    << "; at triple-degenerate points: " << tripleEnds << "; near the boundary: " << nearBoundary
    << ")\n";
  s << list.str();
  if (count[0] + count[1] > listed)
  {
    s << "  ...\n";
  }
  return s.str();
}

vtkSmartPointer<vtkAlgorithm> MakeSource(const AnalyzeOptions& o, std::string& title)
{
  vtkSmartPointer<vtkAnalyticFlowSource> source;
  if (o.Source == "sullivan" || o.Source == "twosullivan")
  {
    auto s = vtkSmartPointer<vtkSullivanVortexSource>::New();
    if (o.Source == "twosullivan")
    {
      s->TwoVorticesOn();
      s->SetVortexCenter(-2.0, 0.0);
      s->SetSecondVortexCenter(2.0, 0.0);
      s->SetBounds(-6.0, 6.0, -4.0, 4.0, 0.0, 4.0);
      title = "Two Sullivan vortices";
    }
    else
    {
      title = "Sullivan vortex";
    }
    source = s;
  }
  else if (o.Source == "abc")
  {
    source = vtkSmartPointer<vtkABCFlowSource>::New();
    title = "ABC flow";
  }
  else if (o.Source == "tornado")
  {
    source = vtkSmartPointer<vtkTornadoSource>::New();
    title = "Crawfis tornado";
  }
  else
  {
    source = vtkSmartPointer<vtkBenardConvectionSource>::New();
    title = "Rayleigh-Benard convection";
  }
  source->SetDimensions(o.Dimensions, o.Dimensions, o.Dimensions);
  return source;
}

/// Per point of @p ds: 1 when a cell interpolates it. Cells listing more
/// ids than their linear type has (e.g. 20-node hexahedra stored as
/// VTK_HEXAHEDRON) use only their corners, as VTK does; points of no cell
/// count as unused. Data sets without explicit cells use every point.
std::vector<char> CornerPoints(vtkDataSet* ds)
{
  const vtkIdType n = ds->GetNumberOfPoints();
  auto* grid = vtkUnstructuredGrid::SafeDownCast(ds);
  if (!grid || grid->GetNumberOfCells() == 0)
  {
    return std::vector<char>(n, 1);
  }
  std::vector<char> used(n, 0);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    grid->GetCellPoints(c, ids);
    vtkIdType corners = ids->GetNumberOfIds();
    switch (grid->GetCellType(c))
    {
      case VTK_TETRA:
        corners = 4;
        break;
      case VTK_HEXAHEDRON:
      case VTK_VOXEL:
        corners = 8;
        break;
      case VTK_WEDGE:
        corners = 6;
        break;
      case VTK_PYRAMID:
        corners = 5;
        break;
      default:
        break;
    }
    for (vtkIdType k = 0; k < std::min(corners, ids->GetNumberOfIds()); ++k)
    {
      used[ids->GetId(k)] = 1;
    }
  }
  return used;
}

/// Summary statistics over all blocks.
std::string Summarize(vtkDataObject* result, const std::string& title, const ArrayChoice& input,
  bool velocity)
{
  vtkIdType points = 0, counts[3] = { 0, 0, 0 };
  double maxDivergence = 0.0, sumDivergence2 = 0.0, maxStrain = 0.0;
  double modeMin = 1.0, modeMax = -1.0;
  vtkIdType blocks = 0;
  ForEachDataSet(result, [&](vtkDataSet* ds) {
    vtkDataSetAttributes* attributes = input.Association == vtkDataObject::FIELD_ASSOCIATION_CELLS
      ? static_cast<vtkDataSetAttributes*>(ds->GetCellData())
      : static_cast<vtkDataSetAttributes*>(ds->GetPointData());
    vtkDataArray* mode = attributes->GetArray("Mode");
    vtkDataArray* cls = attributes->GetArray("TensorClass");
    vtkDataArray* magnitude = attributes->GetArray("DeviatorMagnitude");
    vtkDataArray* divergence = attributes->GetArray("Divergence");
    if (!mode || !cls || !magnitude)
    {
      return;
    }
    ++blocks;
    const vtkIdType n = mode->GetNumberOfTuples();
    const std::vector<char> used = input.Association == vtkDataObject::FIELD_ASSOCIATION_POINTS
      ? CornerPoints(ds)
      : std::vector<char>(n, 1);
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (!used[i])
      {
        continue; // e.g. a mid-side node the linear cells do not interpolate
      }
      ++points;
      const int c = static_cast<int>(cls->GetComponent(i, 0));
      counts[c < 0 || c > 2 ? 0 : c]++;
      modeMin = std::min(modeMin, mode->GetComponent(i, 0));
      modeMax = std::max(modeMax, mode->GetComponent(i, 0));
      maxStrain = std::max(maxStrain, magnitude->GetComponent(i, 0));
      if (divergence)
      {
        const double d = divergence->GetComponent(i, 0);
        maxDivergence = std::max(maxDivergence, std::abs(d));
        sumDivergence2 += d * d;
      }
    }
  });
  std::ostringstream s;
  const double total = points > 0 ? double(points) : 1.0;
  s << "dataset:             " << title << "\n";
  s << "input array:         " << input.Name << " (" << (velocity ? "velocity" : "tensor") << ", "
    << (input.Association == vtkDataObject::FIELD_ASSOCIATION_CELLS ? "cell" : "point")
    << " data)\n";
  s << "blocks:              " << blocks << "\n";
  s << "samples:             " << points << "\n";
  char line[256];
  std::snprintf(line, sizeof line,
    "linear / planar / neutral: %.1f%% / %.1f%% / %.1f%%\n", 100.0 * counts[1] / total,
    100.0 * counts[2] / total, 100.0 * counts[0] / total);
  s << line;
  std::snprintf(line, sizeof line, "mode range:          [%+.4f, %+.4f]\n", modeMin, modeMax);
  s << line;
  std::snprintf(line, sizeof line, "max |deviator|:      %.6g\n", maxStrain);
  s << line;
  if (velocity)
  {
    std::snprintf(line, sizeof line,
      "divergence:          max |div u| = %.3g, rms = %.3g (relative to max |dev S|: %.3g)\n",
      maxDivergence, std::sqrt(sumDivergence2 / total),
      maxStrain > 0 ? maxDivergence / maxStrain : 0.0);
    s << line;
  }
  return s.str();
}

} // namespace

int RunAnalyze(const AnalyzeOptions& o)
{
  ProgressBar progress(!o.Quiet);
  ErrorCollector errors;

  // ---- input
  vtkSmartPointer<vtkAlgorithm> producer;
  std::string title;
  if (!o.Input.empty())
  {
    std::ifstream probe(o.Input, std::ios::binary);
    if (!probe)
    {
      std::cerr << "tensorscope: cannot open input file '" << o.Input << "'\n";
      return 2;
    }
    std::string unreadable;
    producer = MakeReader(o, unreadable); // tsReaders.h
    if (!producer)
    {
      std::cerr << "tensorscope: " << unreadable << "\n";
      return 2;
    }
    title = fs::path(o.Input).filename().string();
  }
  else
  {
    producer = MakeSource(o, title);
  }
  errors.Watch(producer);
  progress.Watch(producer, o.Input.empty() ? "sampling " + o.Source : "reading");
  producer->Update();
  progress.Done();
  vtkDataObject* data = producer->GetOutputDataObject(0);
  vtkDataSet* first = data ? FirstDataSet(data) : nullptr;
  if (!errors.Empty() || !first)
  {
    std::cerr << "tensorscope: cannot read '" << (o.Input.empty() ? o.Source : o.Input) << "'"
              << (errors.Empty() ? ": it holds no data set with points" : ":\n  " + errors.Text())
              << "\n";
    return 2;
  }

  // ---- array
  std::string problem;
  const std::string requested = o.Array.empty() && o.Input.empty() ? "Velocity" : o.Array;
  const ArrayChoice array = ChooseArray(first, requested, problem);
  if (array.Name.empty())
  {
    std::cerr << "tensorscope: " << problem << "\n";
    return 2;
  }
  const bool velocity = array.Components == 3;

  // ---- rate of strain (velocity input) and invariants
  vtkNew<vtkRateOfStrainTensor> strain;
  vtkNew<vtkTensorInvariants> invariants;
  errors.Watch(strain);
  errors.Watch(invariants);
  if (velocity)
  {
    strain->SetInputData(data);
    strain->SetInputArrayToProcess(0, 0, 0, array.Association, array.Name.c_str());
    progress.Watch(strain, "rate of strain");
    invariants->SetInputConnection(strain->GetOutputPort());
    invariants->SetInputArrayToProcess(0, 0, 0, array.Association, strain->GetResultArrayName());
  }
  else
  {
    invariants->SetInputData(data);
    invariants->SetInputArrayToProcess(0, 0, 0, array.Association, array.Name.c_str());
  }
  progress.Watch(invariants, "tensor invariants");
  invariants->Update();
  progress.Done();
  vtkDataObject* result = invariants->GetOutputDataObject(0);
  if (!errors.Empty() || !result || !FirstDataSet(result))
  {
    std::cerr << "tensorscope: analysis failed:\n  " << errors.Text() << "\n";
    return 1;
  }

  // ---- files
  std::error_code ec;
  fs::create_directories(o.OutputDirectory, ec);
  if (ec)
  {
    std::cerr << "tensorscope: cannot create output folder '" << o.OutputDirectory
              << "': " << ec.message() << "\n";
    return 2;
  }
  std::string failure;
  const std::string dataFile =
    WriteXML(result, o.OutputDirectory, "tensors", errors, progress, failure);
  if (dataFile.empty())
  {
    std::cerr << "tensorscope: " << failure << "\n";
    return 1;
  }

  // ---- degenerate curves (thesis 6.2) of the rate of strain or the given tensor
  vtkNew<vtkDegenerateCurves> degenerate;
  std::string curveSummary, curvesFile, transitionsFile;
  const bool curves = o.Curves && array.Association == vtkDataObject::FIELD_ASSOCIATION_POINTS;
  if (curves)
  {
    degenerate->SetInputConnection(invariants->GetOutputPort());
    degenerate->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
      velocity ? strain->GetResultArrayName() : array.Name.c_str());
    double b[6];
    DataBounds(result, b);
    const double diagonal = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) +
      (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
    degenerate->SetMinimumLength(o.MinCurveLength * diagonal);
    degenerate->SetMinimumStrength(o.MinCurveStrength);
    degenerate->SetMaximumGap(o.MaxCurveGap);
    degenerate->SetTripleDegenerateThreshold(o.TripleThreshold);
    errors.Watch(degenerate);
    progress.Watch(degenerate, "degenerate curves");
    degenerate->Update();
    progress.Done();
    if (!errors.Empty())
    {
      std::cerr << "tensorscope: degenerate curves failed:\n  " << errors.Text() << "\n";
      return 1;
    }
    curvesFile = WriteXML(degenerate->GetOutputDataObject(0), o.OutputDirectory,
      "degenerate-curves", errors, progress, failure);
    transitionsFile = curvesFile.empty() ? std::string() : WriteXML(
      degenerate->GetOutputDataObject(1), o.OutputDirectory, "transition-points", errors, progress, failure);
    if (curvesFile.empty() || transitionsFile.empty())
    {
      std::cerr << "tensorscope: " << failure << "\n";
      return 1;
    }
    curveSummary =
      SummarizeCurves(degenerate->GetOutputDataObject(0), degenerate->GetOutputDataObject(1));
  }
  else if (o.Curves)
  {
    curveSummary = "degenerate curves:   skipped (they need point data; the tensors are cell data)\n";
  }

  // ---- neutral and traceless surfaces (thesis 2.2.1, 6.1.1)
  const bool pointTensors = array.Association == vtkDataObject::FIELD_ASSOCIATION_POINTS;
  const char* tensorName = velocity ? strain->GetResultArrayName() : array.Name.c_str();
  vtkNew<vtkNeutralSurface> neutral;
  vtkNew<vtkTracelessSurface> traceless;
  std::string surfaceSummary, neutralFile, tracelessFile, warning;
  vtkNew<vtkCallbackCommand> warnings; // a warning is a result here (e.g. traceless everywhere)
  warnings->SetClientData(&warning);
  warnings->SetCallback([](vtkObject*, unsigned long, void* text, void* message) {
    std::string m = message ? static_cast<const char*>(message) : "";
    const auto pos = m.find("): ");
    if (m.rfind("Warning:", 0) == 0 && pos != std::string::npos)
    {
      m = m.substr(pos + 3);
    }
    while (!m.empty() && (m.back() == '\n' || m.back() == ' '))
    {
      m.pop_back();
    }
    *static_cast<std::string*>(text) = m;
  });
  for (int which = 0; which < 2; ++which)
  {
    vtkPolyDataAlgorithm* filter = which == 0 ? static_cast<vtkPolyDataAlgorithm*>(neutral)
                                              : static_cast<vtkPolyDataAlgorithm*>(traceless);
    const char* label = which == 0 ? "neutral surface:     " : "traceless surface:   ";
    if (!(which == 0 ? o.Neutral : o.Traceless))
    {
      continue;
    }
    if (!pointTensors)
    {
      surfaceSummary += std::string(label) + "skipped (it needs point data; the tensors are cell data)\n";
      continue;
    }
    filter->SetInputConnection(invariants->GetOutputPort());
    filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, tensorName);
    if (which == 0)
    {
      neutral->SetMinimumStrength(o.MinNeutralStrength);
    }
    errors.Watch(filter);
    filter->AddObserver(vtkCommand::WarningEvent, warnings);
    warning.clear();
    progress.Watch(filter, which == 0 ? "neutral surface" : "traceless surface");
    filter->Update();
    progress.Done();
    if (!errors.Empty())
    {
      std::cerr << "tensorscope: " << (which == 0 ? "neutral" : "traceless")
                << " surface failed:\n  " << errors.Text() << "\n";
      return 1;
    }
    const std::string counts = SummarizeSurface(filter->GetOutputDataObject(0));
    if (!warning.empty() && counts.rfind("0 triangles", 0) == 0)
    {
      // e.g. "the tensor field ... is traceless everywhere ...": no file.
      const auto colon = warning.find(": ");
      surfaceSummary += std::string(label) + "none (" +
        (colon == std::string::npos ? warning : warning.substr(colon + 2)) + ")\n";
      continue;
    }
    std::string& file = which == 0 ? neutralFile : tracelessFile;
    file = WriteXML(filter->GetOutputDataObject(0), o.OutputDirectory,
      which == 0 ? "neutral-surface" : "traceless-surface", errors, progress, failure);
    if (file.empty())
    {
      std::cerr << "tensorscope: " << failure << "\n";
      return 1;
    }
    std::string adaptive;
    if (which == 0)
    {
      // The adaptive A-patch subdivision (vtkNeutralSurface field data).
      double subdivided = 0.0, uncertified = 0.0;
      ForEachDataSet(filter->GetOutputDataObject(0), [&](vtkDataSet* ds) {
        auto value = [&](const char* arrayName) {
          vtkDataArray* a = ds->GetFieldData()->GetArray(arrayName);
          return a ? a->GetComponent(0, 0) : 0.0;
        };
        subdivided += value("AdaptiveTetrahedra");
        uncertified += value("UncertifiedTetrahedra");
      });
      std::ostringstream line;
      line << "; A-patch subdivision: " << static_cast<long long>(subdivided)
           << " tetrahedra subdivided, " << static_cast<long long>(uncertified) << " uncertified";
      adaptive = line.str();
    }
    surfaceSummary += std::string(label) + counts + adaptive + "\n";
  }

  // ---- hyperstreamlines (thesis 6.3), evenly spaced (thesis 5.5.2)
  static const char* fieldNames[3] = { "major", "medium", "minor" };
  vtkNew<vtkHyperstreamlines> hyper;
  std::string hyperSummary, hyperFile;
  const bool lines =
    o.Hyperstreamlines >= 0 && array.Association == vtkDataObject::FIELD_ASSOCIATION_POINTS;
  if (lines)
  {
    hyper->SetInputConnection(invariants->GetOutputPort());
    hyper->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
      velocity ? strain->GetResultArrayName() : array.Name.c_str());
    hyper->SetEigenvectorField(o.Hyperstreamlines);
    hyper->SetSeedingModeToEvenlySpaced();
    double b[6];
    DataBounds(result, b);
    const double diagonal = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) +
      (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
    hyper->SetSeparationDistance(o.Separation * diagonal);
    errors.Watch(hyper);
    progress.Watch(hyper, "hyperstreamlines");
    hyper->Update();
    progress.Done();
    if (!errors.Empty())
    {
      std::cerr << "tensorscope: hyperstreamlines failed:\n  " << errors.Text() << "\n";
      return 1;
    }
    hyperFile = WriteXML(hyper->GetOutputDataObject(0), o.OutputDirectory, "hyperstreamlines",
      errors, progress, failure);
    if (hyperFile.empty())
    {
      std::cerr << "tensorscope: " << failure << "\n";
      return 1;
    }
    vtkIdType count = 0, points = 0;
    ForEachDataSet(hyper->GetOutputDataObject(0), [&](vtkDataSet* poly) {
      count += poly->GetNumberOfCells();
      points += poly->GetNumberOfPoints();
    });
    std::ostringstream line;
    line << "hyperstreamlines:    " << count << " " << fieldNames[o.Hyperstreamlines]
         << " eigenvector lines, " << points << " points, separation " << o.Separation
         << " of the diagonal\n";
    hyperSummary = line.str();
  }
  else if (o.Hyperstreamlines >= 0)
  {
    hyperSummary = "hyperstreamlines:    skipped (they need point data; the tensors are cell data)\n";
  }

  // ---- traceless superquadric glyphs (thesis 6.3) on a regular grid of the
  // slice through the centre (vertical for the default normal y, Fig. 6.1b)
  vtkNew<vtkTracelessSuperquadricGlyphs> glyphs;
  std::string glyphSummary, glyphFile;
  const bool drawGlyphs = o.Glyphs && pointTensors;
  if (drawGlyphs)
  {
    double b[6];
    DataBounds(result, b);
    const int axis = o.SliceNormal == 'x' ? 0 : (o.SliceNormal == 'z' ? 2 : 1);
    const int u = axis == 0 ? 1 : 0, v = axis == 2 ? 1 : 2;
    const double eu = b[2 * u + 1] - b[2 * u], ev = b[2 * v + 1] - b[2 * v];
    const int nu = 24;
    const int nv = std::clamp(static_cast<int>(std::lround(nu * ev / std::max(eu, 1e-300))), 4, 48);
    const double spacing = std::min(eu / nu, ev / nv);
    // Glyph centres at the cell centres of an nu x nv grid on the slice.
    double origin[3], p1[3], p2[3];
    for (int a = 0; a < 3; ++a)
    {
      origin[a] = p1[a] = p2[a] = 0.5 * (b[2 * a] + b[2 * a + 1]);
    }
    origin[u] = p2[u] = b[2 * u] + 0.5 * eu / nu;
    p1[u] = b[2 * u + 1] - 0.5 * eu / nu;
    origin[v] = p1[v] = b[2 * v] + 0.5 * ev / nv;
    p2[v] = b[2 * v + 1] - 0.5 * ev / nv;
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(origin);
    plane->SetPoint1(p1);
    plane->SetPoint2(p2);
    plane->SetResolution(nu - 1, nv - 1);
    vtkNew<vtkCompositeDataProbeFilter> probe;
    probe->SetInputConnection(plane->GetOutputPort());
    probe->SetSourceConnection(invariants->GetOutputPort());
    probe->Update();
    glyphs->SetInputConnection(probe->GetOutputPort());
    glyphs->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, tensorName);
    // One size (0.45 of the grid spacing) so that shape and orientation read
    // everywhere; points of the slice outside the data have zero tensors and
    // no glyph.
    glyphs->ScaleByMagnitudeOff();
    glyphs->SetScaleFactor(0.45 * spacing);
    glyphs->SetThetaResolution(24);
    glyphs->SetPhiResolution(12);
    errors.Watch(glyphs);
    progress.Watch(glyphs, "glyphs");
    glyphs->Update();
    progress.Done();
    if (!errors.Empty())
    {
      std::cerr << "tensorscope: glyphs failed:\n  " << errors.Text() << "\n";
      return 1;
    }
    glyphFile = WriteXML(glyphs->GetOutputDataObject(0), o.OutputDirectory, "glyphs", errors,
      progress, failure);
    if (glyphFile.empty())
    {
      std::cerr << "tensorscope: " << failure << "\n";
      return 1;
    }
    const vtkIdType perGlyph = 24 * 13;
    vtkIdType classes[3] = { 0, 0, 0 };
    vtkDataSet* out = vtkDataSet::SafeDownCast(glyphs->GetOutputDataObject(0));
    if (vtkDataArray* c = out ? out->GetPointData()->GetArray("TensorClass") : nullptr)
    {
      for (vtkIdType i = 0; i < c->GetNumberOfTuples(); i += perGlyph)
      {
        ++classes[std::clamp(static_cast<int>(c->GetTuple1(i)), 0, 2)];
      }
    }
    std::ostringstream line;
    line << "glyphs:              " << (out ? out->GetNumberOfPoints() / perGlyph : 0)
         << " traceless superquadric glyphs on the slice normal to " << o.SliceNormal << " ("
         << classes[1] << " linear, " << classes[2] << " planar, " << classes[0] << " neutral)\n";
    glyphSummary = line.str();
  }

  const std::string summary = Summarize(result, title, array, velocity) + curveSummary +
    surfaceSummary + hyperSummary + glyphSummary;
  std::ofstream(fs::path(o.OutputDirectory) / "summary.txt") << summary;
  std::cout << summary << "wrote:               " << dataFile << "\n";
  if (curves)
  {
    std::cout << "wrote:               " << curvesFile << "\n";
    std::cout << "wrote:               " << transitionsFile << "\n";
  }
  for (const std::string& file : { neutralFile, tracelessFile })
  {
    if (!file.empty())
    {
      std::cout << "wrote:               " << file << "\n";
    }
  }
  if (lines)
  {
    std::cout << "wrote:               " << hyperFile << "\n";
  }
  if (drawGlyphs)
  {
    std::cout << "wrote:               " << glyphFile << "\n";
  }

  // ---- picture
  if (o.Picture)
  {
    PictureOptions picture;
    picture.FileName = (fs::path(o.OutputDirectory) / "analysis.png").string();
    picture.Size = o.PictureSize;
    picture.SliceNormal = o.SliceNormal;
    picture.Title = title + ": rate-of-strain mode, slice normal to " + o.SliceNormal;
    if (!velocity)
    {
      picture.Title = title + ": tensor mode of '" + array.Name + "', slice normal to " +
        o.SliceNormal;
    }
    const std::string sliceFailure = RenderModeSlice(result, picture);
    if (!sliceFailure.empty())
    {
      std::cerr << "tensorscope: no picture: " << sliceFailure << "\n";
      return 1;
    }
    std::cout << "wrote:               " << picture.FileName << "\n";
    if (curves)
    {
      picture.FileName = (fs::path(o.OutputDirectory) / "degenerate-curves.png").string();
      picture.Title = title + ": degenerate curves of the " +
        (velocity ? std::string("rate of strain") : "tensor '" + array.Name + "'");
      const std::string curveFailure = RenderDegenerateCurves(degenerate->GetOutputDataObject(0),
        degenerate->GetOutputDataObject(1), result, picture);
      if (!curveFailure.empty())
      {
        std::cerr << "tensorscope: no picture: " << curveFailure << "\n";
        return 1;
      }
      std::cout << "wrote:               " << picture.FileName << "\n";
    }
    if (!neutralFile.empty())
    {
      picture.FileName = (fs::path(o.OutputDirectory) / "neutral-surface.png").string();
      // Short: the curves' color key shares the top right corner.
      picture.Title = title + ": neutral surface" + (curves ? " + degenerate curves" : "") +
        (velocity ? std::string() : " of '" + array.Name + "'");
      const std::string neutralFailure = RenderNeutralSurface(neutral->GetOutputDataObject(0),
        curves ? degenerate->GetOutputDataObject(0) : nullptr,
        curves ? degenerate->GetOutputDataObject(1) : nullptr, result, picture);
      if (!neutralFailure.empty())
      {
        std::cerr << "tensorscope: no picture: " << neutralFailure << "\n";
        return 1;
      }
      std::cout << "wrote:               " << picture.FileName << "\n";
    }
    if (lines)
    {
      picture.FileName = (fs::path(o.OutputDirectory) / "hyperstreamlines.png").string();
      picture.Title = title + ": " + fieldNames[o.Hyperstreamlines] +
        " hyperstreamlines of the " +
        (velocity ? std::string("rate of strain") : "tensor '" + array.Name + "'");
      const std::string lineFailure =
        RenderHyperstreamlines(hyper->GetOutputDataObject(0), result, o.Hyperstreamlines, picture);
      if (!lineFailure.empty())
      {
        std::cerr << "tensorscope: no picture: " << lineFailure << "\n";
        return 1;
      }
      std::cout << "wrote:               " << picture.FileName << "\n";
    }
    if (drawGlyphs)
    {
      picture.FileName = (fs::path(o.OutputDirectory) / "glyphs.png").string();
      picture.Title = title + ": traceless superquadric glyphs, slice normal to " + o.SliceNormal;
      const std::string glyphFailure = RenderGlyphs(glyphs->GetOutputDataObject(0), result, picture);
      if (!glyphFailure.empty())
      {
        std::cerr << "tensorscope: no picture: " << glyphFailure << "\n";
        return 1;
      }
      std::cout << "wrote:               " << picture.FileName << "\n";
    }
  }
  return 0;
}

} // namespace tensorscope::cli
