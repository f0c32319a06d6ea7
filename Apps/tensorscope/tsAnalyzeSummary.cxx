#include "tsAnalyzeSummary.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTriangle.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <set>
#include <sstream>
#include <tuple>
#include <vector>

namespace tensorscope::cli
{
namespace
{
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

/// Field-data value @p name summed over the leaves of @p data (0 when absent).
double FieldSum(vtkDataObject* data, const char* name)
{
  double sum = 0.0;
  ForEachDataSet(data, [&](vtkDataSet* ds) {
    if (vtkDataArray* a = ds->GetFieldData()->GetArray(name))
    {
      sum += a->GetComponent(0, 0);
    }
  });
  return sum;
}

/// Field-data value @p name of the first leaf that has it (-1: none).
double FieldValue(vtkDataObject* data, const char* name)
{
  double value = -1.0;
  ForEachDataSet(data, [&](vtkDataSet* ds) {
    if (value < 0.0)
    {
      if (vtkDataArray* a = ds->GetFieldData()->GetArray(name))
      {
        value = a->GetComponent(0, 0);
      }
    }
  });
  return value;
}
} // namespace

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
std::string SummarizeNoise(vtkDataObject* result, vtkDataObject* curves, double significantDeviator,
  const std::string& scaleNote)
{
  std::ostringstream s;
  char line[256];
  const double velocityNoise = FieldValue(result, "VelocityNoise");
  const double floor = curves ? FieldValue(curves, "NoiseFloor") : FieldValue(result, "NoiseFloor");
  const double source = curves ? FieldValue(curves, "NoiseFloorSource") : 1.0;
  if (velocityNoise >= 0.0)
  {
    std::snprintf(line, sizeof line, "noise:               velocity %.4g (standard deviation, estimated)\n",
      velocityNoise);
    s << line;
  }
  if (floor >= 0.0)
  {
    const char* from = source == 2.0 ? "given" : source == 1.0 ? "propagated from the input's noise"
                                                                 : "estimated from the tensors";
    std::snprintf(line, sizeof line, "noise floor:         %.4g (deviator, eigenvalue units; %s)\n", floor, from);
    s << line;
  }
  if (!scaleNote.empty())
  {
    s << "scale:               " << scaleNote << "\n";
  }
  const double missing = FieldSum(result, "MissingValues");
  const double missingTensors = FieldSum(result, "MissingTensors");
  if (missing > 0.0 || missingTensors > 0.0)
  {
    std::snprintf(line, sizeof line,
      "missing values:      %.0f input samples (NaN/Inf or masked); %.0f tensors left out\n",
      missing, missingTensors);
    s << line;
  }
  if (significantDeviator > 0.0)
  {
    long long total = 0, significant = 0;
    ForEachDataSet(result, [&](vtkDataSet* ds) {
      if (vtkDataArray* m = ds->GetPointData()->GetArray("DeviatorMagnitude"))
      {
        for (vtkIdType i = 0; i < m->GetNumberOfTuples(); ++i)
        {
          const double v = m->GetComponent(i, 0);
          total += std::isfinite(v) ? 1 : 0;
          significant += v >= significantDeviator ? 1 : 0;
        }
      }
    });
    std::snprintf(line, sizeof line,
      "significant region:  %.1f%% of the samples (deviator >= %.3g, the signal-to-noise threshold)\n",
      total > 0 ? 100.0 * double(significant) / double(total) : 0.0, significantDeviator);
    s << line;
  }
  return s.str();
}

std::string SummarizeCurves(
  vtkDataObject* curves, vtkDataObject* transitions, double minimumSignificance)
{
  struct Row
  {
    double Significance;
    int Id, Planar, Closed, Transitions, Winding;
    double Length;
  };
  std::vector<Row> rows;
  long long all = 0;
  double allLength = 0.0;
  const double levels[4] = { 10.0, 3.0, 1.0, 0.3 };
  long long byLevel[4] = { 0, 0, 0, 0 };
  ForEachDataSet(curves, [&](vtkDataSet* poly) {
    vtkCellData* cd = poly->GetCellData();
    vtkDataArray* lp = cd->GetArray("LinearPlanar");
    vtkDataArray* isClosed = cd->GetArray("Closed");
    vtkDataArray* len = cd->GetArray("Length");
    vtkDataArray* tp = cd->GetArray("NumberOfTransitionPoints");
    vtkDataArray* winding = cd->GetArray("Winding");
    vtkDataArray* significance = cd->GetArray("Significance");
    vtkDataArray* id = cd->GetArray("CurveId");
    if (!lp || !isClosed || !len || !tp || !winding || !significance || !id)
    {
      return;
    }
    for (vtkIdType c = 0; c < poly->GetNumberOfCells(); ++c)
    {
      ++all;
      allLength += len->GetComponent(c, 0);
      for (int l = 0; l < 4; ++l)
      {
        byLevel[l] += significance->GetComponent(c, 0) >= levels[l] ? 1 : 0;
      }
      if (significance->GetComponent(c, 0) >= minimumSignificance)
      {
        rows.push_back({ significance->GetComponent(c, 0), static_cast<int>(id->GetComponent(c, 0)),
          static_cast<int>(lp->GetComponent(c, 0)), static_cast<int>(isClosed->GetComponent(c, 0)),
          static_cast<int>(tp->GetComponent(c, 0)), static_cast<int>(winding->GetComponent(c, 0)),
          len->GetComponent(c, 0) });
      }
    }
  });
  std::stable_sort(rows.begin(), rows.end(),
    [](const Row& a, const Row& b) { return a.Significance > b.Significance; });
  int count[2] = { 0, 0 }, closed = 0, linked = 0, transitionsOnKept = 0;
  double length = 0.0;
  for (const Row& r : rows)
  {
    count[r.Planar ? 1 : 0]++;
    closed += r.Closed;
    linked += r.Winding != 0 ? 1 : 0;
    length += r.Length;
    transitionsOnKept += r.Transitions;
  }
  vtkIdType transitionCount = 0;
  ForEachDataSet(transitions, [&](vtkDataSet* poly) { transitionCount += poly->GetNumberOfPoints(); });
  std::ostringstream s;
  char line[200];
  const double triple = FieldSum(curves, "TripleDegenerateTetrahedra");
  const double tets = FieldSum(curves, "Tetrahedra");
  const double noiseTets = FieldSum(curves, "NoiseTetrahedra");
  if (triple > 0.0)
  {
    std::snprintf(line, sizeof line,
      "not searched:        %.0f of %.0f tetrahedra (%.1f%%): nearly isotropic or below the noise (%.0f)\n",
      triple, tets, tets > 0.0 ? 100.0 * triple / tets : 0.0, noiseTets);
    s << line;
  }
  if (FieldSum(curves, "MissingTetrahedra") > 0.0)
  {
    std::snprintf(line, sizeof line, "missing:             %.0f tetrahedra touch a missing value\n",
      FieldSum(curves, "MissingTetrahedra"));
    s << line;
  }
  std::snprintf(line, sizeof line,
    "degenerate curves:   %zu significant (significance >= %g) of %lld, length %.4g of %.4g\n",
    rows.size(), minimumSignificance, all, length, allLength);
  s << line;
  s << "  significant:       " << count[0] << " linear, " << count[1] << " planar; " << closed
    << " closed, " << linked << " with nonzero winding; " << transitionsOnKept
    << " transition points\n";
  s << "  by significance:   >= 10: " << byLevel[0] << ", >= 3: " << byLevel[1]
    << ", >= 1: " << byLevel[2] << ", >= 0.3: " << byLevel[3]
    << " curves (--min-significance F draws another level)\n";
  s << "transition points:   " << transitionCount << " on all curves\n";
  s << "curve gaps joined:   " << FieldSum(curves, "JoinedGaps") << " (ends left inside the domain: "
    << FieldSum(curves, "DanglingEnds") << "; at triple-degenerate points: "
    << FieldSum(curves, "TripleDegenerateEnds") << "; near the boundary: "
    << FieldSum(curves, "NearBoundaryEnds") << ")\n";
  const std::size_t listed = std::min<std::size_t>(rows.size(), 12);
  for (std::size_t k = 0; k < listed; ++k)
  {
    const Row& r = rows[k];
    std::snprintf(line, sizeof line,
      "  curve %4d: %-7s %-4s length %9.4g, significance %8.3g, %d transition point(s), winding %+d\n",
      r.Id, r.Planar ? "planar" : "linear", r.Closed ? "loop" : "open", r.Length,
      std::min(r.Significance, 9.99e99), r.Transitions, r.Winding);
    s << line;
  }
  if (rows.size() > listed)
  {
    s << "  ... " << rows.size() - listed << " more significant curves\n";
  }
  return s.str();
}

void SignificantCurves(vtkDataObject* curves, vtkDataObject* transitions,
  double minimumSignificance, vtkSmartPointer<vtkPolyData>& keptCurves,
  vtkSmartPointer<vtkPolyData>& keptTransitions)
{
  keptCurves = vtkSmartPointer<vtkPolyData>::New();
  keptTransitions = vtkSmartPointer<vtkPolyData>::New();
  // Curve ids are per block: a kept curve is (block, id).
  std::set<std::pair<int, int>> kept;
  int block = 0;
  std::vector<std::pair<vtkPolyData*, std::vector<vtkIdType>>> chosen;
  ForEachDataSet(curves, [&](vtkDataSet* ds) {
    auto* poly = vtkPolyData::SafeDownCast(ds);
    vtkDataArray* significance = poly ? poly->GetCellData()->GetArray("Significance") : nullptr;
    vtkDataArray* id = poly ? poly->GetCellData()->GetArray("CurveId") : nullptr;
    std::vector<vtkIdType> cells;
    for (vtkIdType c = 0; significance && id && c < poly->GetNumberOfCells(); ++c)
    {
      if (significance->GetComponent(c, 0) >= minimumSignificance)
      {
        cells.push_back(c);
        kept.emplace(block, static_cast<int>(id->GetComponent(c, 0)));
      }
    }
    if (poly)
    {
      chosen.emplace_back(poly, cells);
    }
    ++block;
  });
  // Copy the chosen cells with their point and cell data (one output).
  bool initialised = false;
  for (auto& [poly, cells] : chosen)
  {
    if (!initialised)
    {
      keptCurves->GetPointData()->CopyAllocate(poly->GetPointData());
      keptCurves->GetCellData()->CopyAllocate(poly->GetCellData());
      keptCurves->SetPoints(vtkNew<vtkPoints>());
      keptCurves->SetLines(vtkNew<vtkCellArray>());
      initialised = true;
    }
    for (vtkIdType c : cells)
    {
      vtkNew<vtkIdList> ids;
      poly->GetCellPoints(c, ids);
      vtkNew<vtkIdList> copied;
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        const vtkIdType p = keptCurves->GetPoints()->InsertNextPoint(poly->GetPoint(ids->GetId(k)));
        keptCurves->GetPointData()->CopyData(poly->GetPointData(), ids->GetId(k), p);
        copied->InsertNextId(p);
      }
      const vtkIdType cell = keptCurves->GetLines()->InsertNextCell(copied);
      keptCurves->GetCellData()->CopyData(poly->GetCellData(), c, cell);
    }
  }
  block = 0;
  vtkNew<vtkPoints> tp;
  vtkNew<vtkCellArray> verts;
  bool tInitialised = false;
  ForEachDataSet(transitions, [&](vtkDataSet* ds) {
    vtkDataArray* id = ds->GetPointData()->GetArray("CurveId");
    if (!tInitialised)
    {
      keptTransitions->GetPointData()->CopyAllocate(ds->GetPointData());
      tInitialised = true;
    }
    for (vtkIdType i = 0; id && i < ds->GetNumberOfPoints(); ++i)
    {
      if (kept.count({ block, static_cast<int>(id->GetComponent(i, 0)) }))
      {
        const vtkIdType p = tp->InsertNextPoint(ds->GetPoint(i));
        verts->InsertNextCell(1, &p);
        keptTransitions->GetPointData()->CopyData(ds->GetPointData(), i, p);
      }
    }
    ++block;
  });
  keptTransitions->SetPoints(tp);
  keptTransitions->SetVerts(verts);
}

double SignificantLength(vtkDataObject* curves, double minimumSignificance)
{
  double length = 0.0;
  ForEachDataSet(curves, [&](vtkDataSet* ds) {
    vtkDataArray* significance = ds->GetCellData()->GetArray("Significance");
    vtkDataArray* len = ds->GetCellData()->GetArray("Length");
    for (vtkIdType c = 0; significance && len && c < ds->GetNumberOfCells(); ++c)
    {
      length += significance->GetComponent(c, 0) >= minimumSignificance ? len->GetComponent(c, 0) : 0.0;
    }
  });
  return length;
}

} // namespace tensorscope::cli
