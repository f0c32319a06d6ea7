#include "tsFilterSupport.h"

#include "vtkAlgorithm.h"
#include "vtkHexahedron.h"
#include "vtkPyramid.h"
#include "vtkTetra.h"
#include "vtkVoxel.h"
#include "vtkWedge.h"
#include "vtkCellType.h"
#include "vtkSMPThreadLocalObject.h"
#include "vtkIdList.h"
#include "vtkGenericCell.h"
#include "vtkCellData.h"
#include "vtkPointData.h"
#include "vtkCellTypes.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkRectilinearGrid.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredGrid.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace tensorscope
{
namespace
{
/// Calls edge(a, b) for the point ids of every edge of a cell of @p type with
/// points @p pts; false for types without a table here (higher order cells,
/// polyhedra, ...), which the caller handles through vtkGenericCell.
template <class F>
bool ForEachEdge(int type, vtkIdType npts, const vtkIdType* pts, F&& edge)
{
  auto table = [&](const vtkIdType* (*array)(vtkIdType), int edges) {
    for (int e = 0; e < edges; ++e)
    {
      const vtkIdType* ab = array(e);
      edge(pts[ab[0]], pts[ab[1]]);
    }
  };
  switch (type)
  {
    case VTK_EMPTY_CELL:
    case VTK_VERTEX:
    case VTK_POLY_VERTEX:
      return true;
    case VTK_LINE:
    case VTK_POLY_LINE:
      for (vtkIdType i = 0; i + 1 < npts; ++i)
      {
        edge(pts[i], pts[i + 1]);
      }
      return true;
    case VTK_TRIANGLE:
    case VTK_QUAD:
    case VTK_POLYGON:
      for (vtkIdType i = 0; i < npts; ++i)
      {
        edge(pts[i], pts[(i + 1) % npts]);
      }
      return true;
    case VTK_PIXEL:
      if (npts == 4)
      {
        edge(pts[0], pts[1]);
        edge(pts[1], pts[3]);
        edge(pts[3], pts[2]);
        edge(pts[2], pts[0]);
      }
      return true;
    case VTK_TRIANGLE_STRIP:
      for (vtkIdType i = 0; i + 1 < npts; ++i)
      {
        edge(pts[i], pts[i + 1]);
        if (i + 2 < npts)
        {
          edge(pts[i], pts[i + 2]);
        }
      }
      return true;
    case VTK_TETRA:
      table(&vtkTetra::GetEdgeArray, 6);
      return true;
    case VTK_HEXAHEDRON:
      table(&vtkHexahedron::GetEdgeArray, 12);
      return true;
    case VTK_VOXEL:
      table(&vtkVoxel::GetEdgeArray, 12);
      return true;
    case VTK_WEDGE:
      table(&vtkWedge::GetEdgeArray, 9);
      return true;
    case VTK_PYRAMID:
      table(&vtkPyramid::GetEdgeArray, 8);
      return true;
    default:
      return false;
  }
}

} // namespace

void EdgeLengths(vtkDataSet* input, const std::vector<double>& xyz, double& sum, long long& count)
{
  const vtkIdType cells = input->GetNumberOfCells();
  sum = 0.0;
  count = 0;
  if (cells == 0)
  {
    return;
  }
  vtkUnsignedCharArray* ghostArray = input->GetCellGhostArray();
  const unsigned char* ghosts = ghostArray ? ghostArray->GetPointer(0) : nullptr;
  const unsigned char skip = vtkDataSetAttributes::DUPLICATECELL | vtkDataSetAttributes::HIDDENCELL;
  // The first calls from one thread build the cell links that make the
  // queries below thread-safe (vtkPolyData's BuildCells, ...).
  input->GetCellType(0);
  {
    vtkNew<vtkIdList> ids;
    input->GetCellPoints(0, ids);
    vtkNew<vtkGenericCell> cell;
    input->GetCell(0, cell);
  }
  const vtkIdType block = 4096;
  const vtkIdType blocks = (cells + block - 1) / block;
  std::vector<double> blockSum(blocks, 0.0);
  std::vector<long long> blockCount(blocks, 0);
  vtkSMPThreadLocalObject<vtkIdList> idLists;
  vtkSMPThreadLocalObject<vtkGenericCell> genericCells;
  vtkSMPTools::For(0, blocks, [&](vtkIdType first, vtkIdType last) {
    vtkIdList* ids = idLists.Local();
    vtkGenericCell* cell = genericCells.Local();
    for (vtkIdType b = first; b < last; ++b)
    {
      double s = 0.0;
      long long c = 0;
      auto add = [&](vtkIdType p, vtkIdType q) {
        const double dx = xyz[3 * q] - xyz[3 * p], dy = xyz[3 * q + 1] - xyz[3 * p + 1],
                     dz = xyz[3 * q + 2] - xyz[3 * p + 2];
        s += std::sqrt(dx * dx + dy * dy + dz * dz);
        ++c;
      };
      for (vtkIdType id = b * block; id < std::min(cells, (b + 1) * block); ++id)
      {
        if (ghosts && (ghosts[id] & skip))
        {
          continue;
        }
        vtkIdType npts = 0;
        const vtkIdType* pts = nullptr;
        input->GetCellPoints(id, npts, pts, ids);
        if (!ForEachEdge(input->GetCellType(id), npts, pts, add))
        {
          input->GetCell(id, cell);
          for (int e = 0; e < cell->GetNumberOfEdges(); ++e)
          {
            vtkCell* edge = cell->GetEdge(e);
            add(edge->GetPointId(0), edge->GetPointId(1));
          }
        }
      }
      blockSum[b] = s;
      blockCount[b] = c;
    }
  });
  for (vtkIdType b = 0; b < blocks; ++b)
  {
    sum += blockSum[b];
    count += blockCount[b];
  }
}



std::string InputArrayName(vtkAlgorithm* algorithm, int idx)
{
  vtkInformation* info = algorithm->GetInputArrayInformation(idx);
  if (info && info->Has(vtkDataObject::FIELD_NAME()) && *info->Get(vtkDataObject::FIELD_NAME()))
  {
    return std::string("'") + info->Get(vtkDataObject::FIELD_NAME()) + "'";
  }
  if (info && info->Has(vtkDataObject::FIELD_ATTRIBUTE_TYPE()))
  {
    return std::string("(active ") +
      vtkDataSetAttributes::GetAttributeTypeAsString(info->Get(vtkDataObject::FIELD_ATTRIBUTE_TYPE())) +
      ")";
  }
  return "(unnamed)";
}

vtkDataArray* ResolveInputArray(vtkAlgorithm* algorithm, int idx, vtkDataArray* array,
  vtkDataSet* input, const int* allowed, int& association, std::string& name)
{
  name = InputArrayName(algorithm, idx);
  vtkInformation* info = algorithm->GetInputArrayInformation(idx);
  const bool named =
    info && info->Has(vtkDataObject::FIELD_NAME()) && *info->Get(vtkDataObject::FIELD_NAME());
  if (array || named || !input)
  {
    return array;
  }
  // Nothing named and no active attribute: the first array that fits.
  for (const int* wanted = allowed; *wanted; ++wanted)
  {
    for (int where : { vtkDataObject::FIELD_ASSOCIATION_POINTS,
           vtkDataObject::FIELD_ASSOCIATION_CELLS })
    {
      vtkDataSetAttributes* attributes = where == vtkDataObject::FIELD_ASSOCIATION_POINTS
        ? static_cast<vtkDataSetAttributes*>(input->GetPointData())
        : static_cast<vtkDataSetAttributes*>(input->GetCellData());
      for (int i = 0; i < attributes->GetNumberOfArrays(); ++i)
      {
        vtkDataArray* candidate = attributes->GetArray(i);
        if (candidate && candidate->GetName() && candidate->GetNumberOfComponents() == *wanted)
        {
          association = where;
          name = std::string("'") + candidate->GetName() + "'";
          return candidate;
        }
      }
    }
  }
  return nullptr;
}

const char* AssociationName(int association)
{
  return association == vtkDataObject::FIELD_ASSOCIATION_CELLS ? "cell" : "point";
}

std::string CheckNotEmpty(vtkDataSet* input)
{
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return "the input data set is empty (it has no points)";
  }
  return {};
}

std::string CheckVolumetric(vtkDataSet* input)
{
  int dims[3] = { 0, 0, 0 };
  bool structured = false;
  if (auto* image = vtkImageData::SafeDownCast(input))
  {
    image->GetDimensions(dims);
    structured = true;
  }
  else if (auto* rect = vtkRectilinearGrid::SafeDownCast(input))
  {
    rect->GetDimensions(dims);
    structured = true;
  }
  else if (auto* grid = vtkStructuredGrid::SafeDownCast(input))
  {
    grid->GetDimensions(dims);
    structured = true;
  }
  std::ostringstream msg;
  if (structured)
  {
    if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
    {
      const int d = (dims[0] > 1) + (dims[1] > 1) + (dims[2] > 1);
      msg << "the input is a " << d << "D grid (dimensions " << dims[0]
          << " x " << dims[1] << " x " << dims[2]
          << "); derivatives in three directions need a 3D grid with at least 2 points per axis";
    }
    return msg.str();
  }
  if (input->GetNumberOfCells() == 0)
  {
    msg << "the input " << input->GetClassName() << " has " << input->GetNumberOfPoints()
        << " points but no cells; derivatives need volumetric (3D) cells";
    return msg.str();
  }
  int maxDimension = 0;
  if (auto* grid = vtkUnstructuredGrid::SafeDownCast(input))
  {
    vtkUnsignedCharArray* types = grid->GetDistinctCellTypesArray();
    for (vtkIdType i = 0; i < types->GetNumberOfTuples(); ++i)
    {
      maxDimension = std::max(maxDimension, vtkCellTypes::GetDimension(types->GetValue(i)));
    }
  }
  else
  {
    const vtkIdType cells = input->GetNumberOfCells();
    for (vtkIdType i = 0; i < cells && maxDimension < 3; ++i)
    {
      maxDimension = std::max(maxDimension, vtkCellTypes::GetDimension(input->GetCellType(i)));
    }
  }
  if (maxDimension < 3)
  {
    msg << "the input " << input->GetClassName() << " has only " << maxDimension
        << "D cells; derivatives in three directions need volumetric (3D) cells";
  }
  return msg.str();
}

std::string CheckArray(
  vtkDataArray* array, const std::string& name, const char* association, const int* allowed)
{
  std::ostringstream msg;
  if (!array)
  {
    msg << "no " << association << " data array " << name << " in the input";
    if (name.empty() || name[0] != '\'')
    {
      msg.str("");
      msg << "no input array selected and no " << association
          << " data array with a suitable number of components in the input";
    }
    return msg.str();
  }
  const int nc = array->GetNumberOfComponents();
  for (const int* a = allowed; *a; ++a)
  {
    if (*a == nc)
    {
      return {};
    }
  }
  msg << "input array " << name << " has " << nc << " component" << (nc == 1 ? "" : "s")
      << "; expected ";
  std::vector<int> counts;
  for (const int* a = allowed; *a; ++a)
  {
    counts.push_back(*a);
  }
  std::sort(counts.begin(), counts.end());
  for (std::size_t i = 0; i < counts.size(); ++i)
  {
    msg << (i == 0 ? "" : (i + 1 < counts.size() ? ", " : " or ")) << counts[i];
  }
  return msg.str();
}

std::string CheckFinite(vtkDataArray* array, const std::string& name)
{
  const vtkIdType n = array->GetNumberOfTuples();
  const int nc = array->GetNumberOfComponents();
  std::atomic<vtkIdType> count{ 0 };
  std::atomic<vtkIdType> first{ std::numeric_limits<vtkIdType>::max() };
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    double tuple[9];
    std::vector<double> wide(nc > 9 ? nc : 0);
    double* t = nc > 9 ? wide.data() : tuple;
    vtkIdType localCount = 0, localFirst = std::numeric_limits<vtkIdType>::max();
    for (vtkIdType i = begin; i < end; ++i)
    {
      array->GetTuple(i, t);
      for (int c = 0; c < nc; ++c)
      {
        if (!std::isfinite(t[c]))
        {
          ++localCount;
          localFirst = std::min(localFirst, i);
          break;
        }
      }
    }
    count += localCount;
    vtkIdType current = first.load();
    while (localFirst < current && !first.compare_exchange_weak(current, localFirst))
    {
    }
  });
  if (count == 0)
  {
    return {};
  }
  std::ostringstream msg;
  msg << "input array " << name << " has " << count.load()
      << " tuple(s) with NaN or Inf values (first at tuple " << first.load() << ")";
  return msg.str();
}

std::string CheckTensorInput(vtkAlgorithm* self, vtkDataArray* selected, int association,
  vtkDataSet* input, bool emptyPieceAllowed, vtkDataArray*& tensors, std::string& name,
  const char* what)
{
  const int allowed[] = { 9, 6, 0 };
  tensors = ResolveInputArray(self, 0, selected, input, allowed, association, name);
  if (emptyPieceAllowed && input->GetNumberOfPoints() == 0)
  {
    return {};
  }
  std::string problem = CheckNotEmpty(input);
  if (problem.empty())
  {
    problem = CheckArray(tensors, name, AssociationName(association), allowed);
  }
  if (problem.empty() && association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    problem = "the tensor array " + name +
      " is cell data; " + what + " point data (use vtkCellDataToPointData)";
  }
  if (problem.empty())
  {
    problem = CheckVolumetric(input);
  }
  if (problem.empty())
  {
    problem = CheckNotAllMissing(tensors, name);
  }
  return problem;
}

vtkIdType CountMissing(vtkDataArray* array)
{
  const vtkIdType n = array ? array->GetNumberOfTuples() : 0;
  const int nc = array ? array->GetNumberOfComponents() : 0;
  std::atomic<vtkIdType> count{ 0 };
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    std::vector<double> t(nc);
    vtkIdType local = 0;
    for (vtkIdType i = begin; i < end; ++i)
    {
      array->GetTuple(i, t.data());
      for (int c = 0; c < nc; ++c)
      {
        if (!std::isfinite(t[c]))
        {
          ++local;
          break;
        }
      }
    }
    count += local;
  });
  return count.load();
}

std::string CheckNotAllMissing(vtkDataArray* array, const std::string& name)
{
  const vtkIdType n = array->GetNumberOfTuples();
  if (n > 0 && CountMissing(array) == n)
  {
    std::ostringstream s;
    s << "every one of the " << n << " tuples of input array " << name
      << " is NaN or Inf (missing): nothing is left to analyze";
    return s.str();
  }
  return {};
}

bool GridExtent(vtkDataSet* input, int extent[6])
{
  if (auto* image = vtkImageData::SafeDownCast(input))
  {
    image->GetExtent(extent);
    return true;
  }
  if (auto* rect = vtkRectilinearGrid::SafeDownCast(input))
  {
    rect->GetExtent(extent);
    return true;
  }
  if (auto* grid = vtkStructuredGrid::SafeDownCast(input))
  {
    grid->GetExtent(extent);
    return true;
  }
  return false;
}

bool AnyProcess(bool flag, vtkMultiProcessController* controller)
{
  if (!controller)
  {
    return flag;
  }
  int local = flag ? 1 : 0, any = local;
  controller->AllReduce(&local, &any, 1, vtkCommunicator::MAX_OP);
  return any != 0;
}

bool IsDistributed(vtkInformationVector* outputVector)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const int pieces = outputVector->GetInformationObject(0)->Get(
    vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES());
  return controller && controller->GetNumberOfProcesses() > 1 && pieces > 1;
}

} // namespace tensorscope
