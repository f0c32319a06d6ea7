#include "vtkTracelessSurface.h"

#include "tsNeutralSurface.h"
#include "tsSymmetricTensor.h"
#include "tsFilterSupport.h"
#include "tsNoiseEstimate.h"
#include "tsNoiseFloor.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommunicator.h"
#include "vtkContour3DLinearGrid.h"
#include "vtkContourFilter.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkExtractCells.h"
#include "vtkFlyingEdges3D.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkRectilinearGrid.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStructuredGrid.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkTracelessSurface);

namespace
{
using tensorscope::Matrix3;
using tensorscope::Vector3;

/// The contour's mask array: 1 at the points whose surface is kept, 0
/// elsewhere; interpolated to the surface's points, 1 (to rounding) where
/// both ends of the point's edge are kept.
constexpr const char* KeptArrayName = "vtkTracelessSurface_Kept";

/**
 * The change of the trace across the cells around each point: the trace's
 * least-squares linear fit over the point and its neighbours (the points of
 * its cells; on images its 3x3x3 block), and the largest change of that fit
 * to a neighbour, |g . (x_j - x_i)|. The fit averages the noise out (its
 * gradient has a noise a few times smaller than a difference's), so that a
 * change above a few noise floors is the signal's. Missing points (trace
 * NaN, @p missing) take no part and get -1; so does a point whose
 * neighbours do not span 3D. Neighbours are summed in the lexicographic
 * order of their positions (on images: of their offsets), so the value does
 * not depend on point or cell numbering (the same on every piece of a
 * distributed data set).
 */
std::vector<double> TraceChange(vtkDataSet* input, const std::vector<double>& trace,
  const std::vector<char>& missing)
{
  const vtkIdType n = input->GetNumberOfPoints();
  std::vector<double> change(n, -1.0);
  auto* image = vtkImageData::SafeDownCast(input);
  int dims[3] = { 0, 0, 0 };
  Matrix3 axes = Matrix3::Identity(); // image: x = origin + axes ijk
  Vector3 origin = Vector3::Zero();
  if (image)
  {
    image->GetDimensions(dims);
    int extent[6];
    image->GetExtent(extent);
    const Eigen::Map<const Vector3> spacing(image->GetSpacing());
    axes = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(image->GetDirectionMatrix()->GetData()) *
      spacing.asDiagonal();
    origin = Eigen::Map<const Vector3>(image->GetOrigin()) +
      axes * Vector3(extent[0], extent[2], extent[4]);
  }
  else if (n > 0)
  {
    // (builds the point-to-cell links once, before the threads read them)
    vtkNew<vtkIdList> cells;
    input->GetPointCells(0, cells);
    double x[3];
    input->GetPoint(0, x);
  }
  auto position = [&](vtkIdType q, double x[3]) {
    if (image)
    {
      const Vector3 ijk(double(q % dims[0]), double((q / dims[0]) % dims[1]),
        double(q / (vtkIdType(dims[0]) * dims[1])));
      Eigen::Map<Vector3> out(x);
      out = origin + axes * ijk;
    }
    else
    {
      input->GetPoint(q, x);
    }
  };
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    vtkNew<vtkIdList> cells, points;
    std::vector<vtkIdType> ring;
    std::vector<std::pair<std::array<double, 3>, double>> samples;
    for (vtkIdType i = begin; i < end; ++i)
    {
      if (missing[i])
      {
        continue;
      }
      ring.clear();
      if (image)
      {
        const int ijk[3] = { static_cast<int>(i % dims[0]), static_cast<int>((i / dims[0]) % dims[1]),
          static_cast<int>(i / (vtkIdType(dims[0]) * dims[1])) };
        for (int dk = -1; dk <= 1; ++dk)
        {
          for (int dj = -1; dj <= 1; ++dj)
          {
            for (int di = -1; di <= 1; ++di)
            {
              const int q[3] = { ijk[0] + di, ijk[1] + dj, ijk[2] + dk };
              if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= dims[0] || q[1] >= dims[1] ||
                q[2] >= dims[2])
              {
                continue;
              }
              ring.push_back(q[0] + vtkIdType(dims[0]) * (q[1] + vtkIdType(dims[1]) * q[2]));
            }
          }
        }
      }
      else
      {
        input->GetPointCells(i, cells);
        for (vtkIdType c = 0; c < cells->GetNumberOfIds(); ++c)
        {
          input->GetCellPoints(cells->GetId(c), points);
          for (vtkIdType k = 0; k < points->GetNumberOfIds(); ++k)
          {
            ring.push_back(points->GetId(k));
          }
        }
        std::sort(ring.begin(), ring.end());
        ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
      }
      samples.clear();
      for (const vtkIdType q : ring)
      {
        if (!missing[q])
        {
          std::array<double, 3> x;
          position(q, x.data());
          samples.emplace_back(x, trace[q]);
        }
      }
      if (!image)
      {
        // In position order: the same sums whatever the mesh's point order
        // (an image's ring comes in a fixed order already).
        std::sort(samples.begin(), samples.end(),
          [](const auto& a, const auto& b) { return a.first < b.first; });
      }
      if (samples.size() < 4)
      {
        continue;
      }
      Vector3 mean = Vector3::Zero();
      double meanTrace = 0.0;
      for (const auto& sample : samples)
      {
        mean += Eigen::Map<const Vector3>(sample.first.data());
        meanTrace += sample.second;
      }
      mean /= double(samples.size());
      meanTrace /= double(samples.size());
      Matrix3 a = Matrix3::Zero();
      Vector3 b = Vector3::Zero();
      for (const auto& sample : samples)
      {
        const Vector3 d = Eigen::Map<const Vector3>(sample.first.data()) - mean;
        a += d * d.transpose();
        b += (sample.second - meanTrace) * d;
      }
      const double scale = a.trace() / 3.0;
      if (!(scale > 0.0) || !(a.determinant() > 1e-9 * scale * scale * scale))
      {
        continue; // (the neighbours do not span 3D)
      }
      const Vector3 g = a.ldlt().solve(b);
      double x[3];
      position(i, x);
      const Eigen::Map<const Vector3> xi(x);
      double largest = 0.0;
      for (const auto& sample : samples)
      {
        largest = std::max(largest, std::abs(g.dot(Eigen::Map<const Vector3>(sample.first.data()) - xi)));
      }
      change[i] = std::isfinite(largest) ? largest : -1.0;
    }
  });
  return change;
}

/// The triangles of @p surface whose three points are kept (mask array
/// KeptArrayName at least 1 - 1e-9: on an edge between kept points), with
/// only the points they use and without the mask; @p dropped counts the
/// others.
vtkSmartPointer<vtkPolyData> KeepSignificant(vtkPolyData* surface, vtkIdType& dropped)
{
  dropped = 0;
  vtkDataArray* kept = surface->GetPointData()->GetArray(KeptArrayName);
  auto out = vtkSmartPointer<vtkPolyData>::New();
  if (!kept)
  {
    out->ShallowCopy(surface);
    return out;
  }
  const vtkIdType np = surface->GetNumberOfPoints();
  std::vector<char> good(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    good[i] = kept->GetComponent(i, 0) >= 1.0 - 1e-9 ? 1 : 0;
  }
  std::vector<vtkIdType> map(np, -1);
  vtkNew<vtkCellArray> polys;
  vtkIdType count = 0;
  vtkCellArray* in = surface->GetPolys();
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < in->GetNumberOfCells(); ++c)
  {
    in->GetCellAtId(c, ids);
    bool keep = ids->GetNumberOfIds() > 0;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds() && keep; ++k)
    {
      keep = good[ids->GetId(k)] != 0;
    }
    if (!keep)
    {
      ++dropped;
      continue;
    }
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      vtkIdType& m = map[ids->GetId(k)];
      if (m < 0)
      {
        m = count++;
      }
      ids->SetId(k, m);
    }
    polys->InsertNextCell(ids);
  }
  vtkNew<vtkPoints> points;
  points->SetDataType(surface->GetPoints() ? surface->GetPoints()->GetDataType() : VTK_DOUBLE);
  points->SetNumberOfPoints(count);
  vtkPointData* pdIn = surface->GetPointData();
  vtkPointData* pdOut = out->GetPointData();
  pdOut->CopyAllocate(pdIn, count);
  for (vtkIdType i = 0; i < np; ++i)
  {
    if (map[i] >= 0)
    {
      points->SetPoint(map[i], surface->GetPoint(i));
      pdOut->CopyData(pdIn, i, map[i]);
    }
  }
  pdOut->RemoveArray(KeptArrayName);
  out->SetPoints(points);
  out->SetPolys(polys);
  return out;
}

/// For structured data (image, rectilinear or structured grid) with ghost
/// cells whose own cells form a box: that box's extent in points, true (the
/// data is cropped to it, keeping its type and so its contouring); false
/// otherwise.
bool OwnedExtent(vtkDataSet* input, int owned[6])
{
  int extent[6];
  if (auto* image = vtkImageData::SafeDownCast(input))
  {
    image->GetExtent(extent);
  }
  else if (auto* rect = vtkRectilinearGrid::SafeDownCast(input))
  {
    rect->GetExtent(extent);
  }
  else if (auto* grid = vtkStructuredGrid::SafeDownCast(input))
  {
    grid->GetExtent(extent);
  }
  else
  {
    return false;
  }
  vtkUnsignedCharArray* ghosts = input->GetCellGhostArray();
  if (!ghosts)
  {
    return false;
  }
  const vtkIdType c[3] = { std::max(extent[1] - extent[0], 1), std::max(extent[3] - extent[2], 1),
    std::max(extent[5] - extent[4], 1) };
  vtkIdType lo[3] = { c[0], c[1], c[2] }, hi[3] = { -1, -1, -1 }, count = 0;
  for (vtkIdType cell = 0; cell < ghosts->GetNumberOfTuples(); ++cell)
  {
    if (ghosts->GetValue(cell) & vtkDataSetAttributes::DUPLICATECELL)
    {
      continue;
    }
    ++count;
    const vtkIdType ijk[3] = { cell % c[0], (cell / c[0]) % c[1], cell / (c[0] * c[1]) };
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], ijk[a]);
      hi[a] = std::max(hi[a], ijk[a]);
    }
  }
  if (count == 0 || count != (hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) * (hi[2] - lo[2] + 1))
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    owned[2 * a] = extent[2 * a] + static_cast<int>(lo[a]);
    owned[2 * a + 1] = extent[2 * a] + static_cast<int>(hi[a]) + 1;
  }
  return true;
}

} // namespace

//------------------------------------------------------------------------------
vtkTracelessSurface::vtkTracelessSurface()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::TENSORS);
}

//------------------------------------------------------------------------------
void vtkTracelessSurface::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TraceTolerance: " << this->TraceTolerance << "\n";
  os << indent << "ComputeNormals: " << (this->ComputeNormals ? "On" : "Off") << "\n";
  os << indent << "NoiseFloor: " << this->NoiseFloor << "\n";
  os << indent << "MinimumSignalToNoise: " << this->MinimumSignalToNoise << "\n";
}

//------------------------------------------------------------------------------
int vtkTracelessSurface::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

//------------------------------------------------------------------------------
int vtkTracelessSurface::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Ghost layers: the trace's fit at a point on a piece's boundary uses the
  // points of its cells on the other side (one layer), and the noise
  // estimate's stencils there two points beyond it (two layers), as one
  // process does.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int ghosts =
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS());
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(),
    ghosts + (this->NoiseFloor < 0.0 ? 2 : 1));
  return 1;
}

//------------------------------------------------------------------------------
int vtkTracelessSurface::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Traceless surface: the input must be a vtkDataSet.");
    return 0;
  }
  // Distributed: every piece, an empty one too, reaches the collectives below
  // in the same order (the extremes, the trace noise floor, the counts).
  const bool parallel = tensorscope::IsDistributed(outputVector);
  vtkMultiProcessController* controller =
    parallel ? vtkMultiProcessController::GetGlobalController() : nullptr;
  vtkDataArray* tensors = nullptr;
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  std::string name;
  // (selected first: it sets association)
  vtkDataArray* selected = this->GetInputArrayToProcess(0, inputVector, association);
  const std::string problem = tensorscope::CheckTensorInput(this, selected, association, input, parallel,
    tensors, name, "the surface needs");
  if (!problem.empty())
  {
    vtkErrorMacro("Traceless surface: " << problem << ".");
    return 0;
  }

  // Trace, symmetric tensor (9 components) and the largest |trace| and ||T||
  // (over the points that are not missing: a NaN or Inf component).
  const vtkIdType n = input->GetNumberOfPoints();
  std::vector<double> traceValues(n);
  std::vector<char> missing(n, 0);
  vtkNew<vtkDoubleArray> trace;
  trace->SetName("Trace");
  trace->SetNumberOfTuples(n);
  vtkNew<vtkDoubleArray> tensor9;
  tensor9->SetName("Tensor");
  tensor9->SetNumberOfComponents(9);
  tensor9->SetNumberOfTuples(n);
  struct Extremes
  {
    double Trace = 0.0;
    double Magnitude = 0.0;
  };
  vtkSMPThreadLocal<Extremes> local;
  const int nc = n > 0 ? tensors->GetNumberOfComponents() : 9;
  // Ghost points (another piece owns them) do not count in the extremes: a
  // downstream filter's ghost request may bring points whose derived values
  // (a gradient at the outer ghost layer) are one-sided.
  vtkUnsignedCharArray* pointGhosts = input->GetPointGhostArray();
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    Extremes& e = local.Local();
    double c[9];
    for (vtkIdType i = begin; i < end; ++i)
    {
      tensors->GetTuple(i, c);
      const tensorscope::Matrix3 t =
        tensorscope::SymmetricPart(tensorscope::TensorFromComponents(c, nc));
      double t9[9];
      if (!t.allFinite())
      {
        // A missing value: a finite stand-in for the contouring (zero trace:
        // every crossing on an edge to it lies on it, and is masked out).
        missing[i] = 1;
        traceValues[i] = std::numeric_limits<double>::quiet_NaN();
        std::fill_n(t9, 9, 0.0);
        tensor9->SetTypedTuple(i, t9);
        trace->SetValue(i, 0.0);
        continue;
      }
      tensorscope::TensorTo9(t, t9);
      tensor9->SetTypedTuple(i, t9);
      trace->SetValue(i, t.trace());
      traceValues[i] = t.trace();
      if (pointGhosts && (pointGhosts->GetValue(i) & vtkDataSetAttributes::DUPLICATEPOINT))
      {
        continue;
      }
      e.Trace = std::max(e.Trace, std::abs(t.trace()));
      e.Magnitude = std::max(e.Magnitude, t.norm());
    }
  });
  double extremes[2] = { 0.0, 0.0 };
  for (const Extremes& e : local)
  {
    extremes[0] = std::max(extremes[0], e.Trace);
    extremes[1] = std::max(extremes[1], e.Magnitude);
  }
  if (controller)
  {
    double global[2] = { 0.0, 0.0 };
    controller->AllReduce(extremes, global, 2, vtkCommunicator::MAX_OP);
    extremes[0] = global[0];
    extremes[1] = global[1];
  }
  if (extremes[0] <= this->TraceTolerance * extremes[1])
  {
    if (n > 0)
    {
      vtkWarningMacro("Traceless surface: the tensor field "
        << name << " is traceless everywhere (max |trace| = " << extremes[0] << " <= "
        << this->TraceTolerance << " max ||T|| = " << this->TraceTolerance * extremes[1]
        << "; e.g. the rate of strain of a divergence-free flow): a traceless volume, no surface.");
    }
    return 1;
  }

  // The trace's noise floor (collective): the property, else the input's
  // field data "TraceNoiseFloor" when every piece has it (the largest), else
  // estimated from the trace as white noise: sigma (tensorscope::
  // EstimateNoise) times the median absolute value of a standard normal
  // (0.674), the median |trace| of the noise, as upstream filters define it.
  int noiseSource = 0;
  const double traceNoise = tensorscope::ResolveNoiseLevel(this->NoiseFloor, n > 0 ? input : nullptr,
    "TraceNoiseFloor", [&]() {
      return tensorscope::EstimateNoise(n > 0 ? input : nullptr, n > 0 ? trace.Get() : nullptr,
               { 0 }, controller)
               .Sigma *
        tensorscope::noise::NormalMedianAbsoluteDeviation;
    }, controller, noiseSource);
  const double threshold = this->MinimumSignalToNoise * traceNoise;
  this->UpdateProgress(0.2);

  // The points the surface is kept at: not missing, and the trace changes
  // across their cells by at least MinimumSignalToNoise noise floors.
  vtkNew<vtkDoubleArray> kept;
  kept->SetName(KeptArrayName);
  kept->SetNumberOfTuples(n);
  {
    const std::vector<double> change = TraceChange(input, traceValues, missing);
    for (vtkIdType i = 0; i < n; ++i)
    {
      kept->SetValue(i, !missing[i] && change[i] >= 0.0 && change[i] >= threshold ? 1.0 : 0.0);
    }
  }
  // Owned cells touching a missing point (counted; their surface is masked).
  vtkUnsignedCharArray* cellGhosts = input->GetCellGhostArray();
  vtkIdType missingCells = 0;
  if (std::find(missing.begin(), missing.end(), 1) != missing.end())
  {
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
    {
      if (cellGhosts && (cellGhosts->GetValue(c) & vtkDataSetAttributes::DUPLICATECELL))
      {
        continue;
      }
      input->GetCellPoints(c, ids);
      bool any = false;
      for (vtkIdType k = 0; k < ids->GetNumberOfIds() && !any; ++k)
      {
        any = missing[ids->GetId(k)] != 0;
      }
      missingCells += any ? 1 : 0;
    }
  }
  this->UpdateProgress(0.3);

  vtkSmartPointer<vtkPolyData> surface;
  vtkIdType dropped = 0;
  if (n > 0)
  {
    // The contour's input: the structure, the trace, the tensor and the mask;
    // cells that another piece owns (duplicate ghosts) removed: structured
    // data cropped to its own box (the same contouring as in serial), other
    // data sets by extracting their own cells.
    vtkSmartPointer<vtkDataSet> copy = vtk::TakeSmartPointer(input->NewInstance());
    copy->CopyStructure(input);
    copy->GetPointData()->AddArray(tensor9);
    copy->GetPointData()->AddArray(kept);
    copy->GetPointData()->SetScalars(trace);
    vtkSmartPointer<vtkDataSet> contourInput = copy;
    int owned[6];
    if (cellGhosts && OwnedExtent(input, owned))
    {
      copy->Crop(owned);
    }
    else if (cellGhosts)
    {
      vtkNew<vtkIdList> owned;
      for (vtkIdType c = 0; c < cellGhosts->GetNumberOfTuples(); ++c)
      {
        if (!(cellGhosts->GetValue(c) & vtkDataSetAttributes::DUPLICATECELL))
        {
          owned->InsertNextId(c);
        }
      }
      if (owned->GetNumberOfIds() < input->GetNumberOfCells())
      {
        vtkNew<vtkExtractCells> extract;
        extract->SetInputData(copy);
        extract->SetCellList(owned);
        extract->Update();
        contourInput = extract->GetOutput();
      }
    }

    auto* grid = vtkUnstructuredGrid::SafeDownCast(contourInput);
    bool allTets = false;
    if (grid)
    {
      allTets = true;
      vtkUnsignedCharArray* types = grid->GetDistinctCellTypesArray();
      for (vtkIdType i = 0; i < types->GetNumberOfTuples(); ++i)
      {
        allTets = allTets && types->GetValue(i) == VTK_TETRA;
      }
    }
    if (vtkImageData::SafeDownCast(contourInput))
    {
      vtkNew<vtkFlyingEdges3D> contour;
      contour->SetInputData(contourInput);
      contour->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Trace");
      contour->SetValue(0, 0.0);
      contour->SetComputeNormals(this->ComputeNormals);
      contour->ComputeGradientsOff();
      contour->ComputeScalarsOn();
      contour->InterpolateAttributesOn();
      contour->Update();
      surface = contour->GetOutput();
    }
    else if (allTets)
    {
      vtkNew<vtkContour3DLinearGrid> contour;
      contour->SetInputData(contourInput);
      contour->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Trace");
      contour->SetValue(0, 0.0);
      contour->MergePointsOn();
      contour->InterpolateAttributesOn();
      contour->SetComputeNormals(this->ComputeNormals);
      contour->ComputeScalarsOn();
      contour->Update();
      surface = vtkPolyData::SafeDownCast(contour->GetOutputDataObject(0));
    }
    else
    {
      vtkNew<vtkContourFilter> contour;
      contour->SetInputData(contourInput);
      contour->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Trace");
      contour->SetValue(0, 0.0);
      contour->ComputeNormalsOff();
      contour->ComputeScalarsOn();
      contour->Update();
      surface = vtkPolyData::SafeDownCast(contour->GetOutputDataObject(0));
      if (surface && this->ComputeNormals)
      {
        vtkNew<vtkPolyDataNormals> normals;
        normals->SetInputData(surface);
        normals->SplittingOff();
        normals->ConsistencyOn();
        normals->Update();
        surface = normals->GetOutput();
      }
    }
    if (!surface)
    {
      vtkErrorMacro("Traceless surface: contouring produced no polygonal output.");
      return 0;
    }
    // Only the triangles whose points are all kept.
    surface = KeepSignificant(surface, dropped);
  }
  this->UpdateProgress(0.8);

  if (surface)
  {
    output->ShallowCopy(surface);
    output->GetCellData()->Initialize();
    vtkPointData* pd = output->GetPointData();
    vtkDataArray* t9 = pd->GetArray("Tensor");
    const vtkIdType m = output->GetNumberOfPoints();
    if (m > 0 && !t9)
    {
      vtkErrorMacro("Traceless surface: contouring lost the tensor array.");
      output->Initialize();
      return 0;
    }
    auto makeArray = [&](const char* arrayName) {
      auto a = vtkSmartPointer<vtkDoubleArray>::New();
      a->SetName(arrayName);
      a->SetNumberOfTuples(m);
      return a;
    };
    auto magnitude = makeArray("Magnitude");
    auto determinant = makeArray("Determinant");
    auto mode = makeArray("Mode");
    auto deviator = makeArray("DeviatorMagnitude");
    auto traceOut = makeArray("Trace");
    vtkSMPTools::For(0, m, [&](vtkIdType begin, vtkIdType end) {
      double c[9];
      for (vtkIdType i = begin; i < end; ++i)
      {
        t9->GetTuple(i, c);
        const tensorscope::Matrix3 t = tensorscope::TensorFrom9(c);
        traceOut->SetValue(i, t.trace());
        magnitude->SetValue(i, t.norm());
        determinant->SetValue(i, t.determinant());
        const auto a = tensorscope::degenerate::detail::DeviatorComponents(t);
        mode->SetValue(i, tensorscope::neutral::ModeOfDeviator(a));
        deviator->SetValue(i, std::sqrt(tensorscope::degenerate::detail::FrobeniusSquared(a)));
      }
    });
    pd->RemoveArray("Trace");
    pd->AddArray(traceOut);
    pd->AddArray(magnitude);
    pd->AddArray(determinant);
    pd->AddArray(deviator);
    pd->SetScalars(mode);
    if (t9)
    {
      pd->SetTensors(t9);
    }
  }
  // Counts (in parallel the whole data set's).
  vtkIdType counts[2] = { missingCells, dropped };
  if (controller)
  {
    vtkIdType global[2] = { 0, 0 };
    controller->AllReduce(counts, global, 2, vtkCommunicator::SUM_OP);
    counts[0] = global[0];
    counts[1] = global[1];
  }
  tensorscope::SetFieldValue(output, "TraceNoiseFloor", traceNoise);
  tensorscope::SetFieldValue(output, "NoiseFloorSource", double(noiseSource));
  tensorscope::SetFieldValue(output, "SearchThreshold", threshold);
  tensorscope::SetFieldValue(output, "MissingCells", double(counts[0]));
  tensorscope::SetFieldValue(output, "InsignificantTriangles", double(counts[1]));
  this->UpdateProgress(1.0);
  return 1;
}
