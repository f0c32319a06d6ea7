#include "tsPicture.h"

#include "vtkDegenerateCurveTubes.h"
#include "vtkDegenerateCurves.h"
#include "vtkHyperstreamlineTubes.h"
#include "vtkLookupTable.h"
#include "vtkPointData.h"

#include "vtkActor.h"
#include "vtkAppendPolyData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCompositeDataSet.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkCutter.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkNew.h"
#include "vtkOutlineFilter.h"
#include "vtkPNGWriter.h"
#include "vtkPlane.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkScalarBarActor.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <vector>

namespace tensorscope::cli
{

namespace
{
/// All polydata leaves of @p data appended into one (or @p data itself).
/// Calls @p f on every leaf data set of @p data.
void ForEachLeaf(vtkDataObject* data, const std::function<void(vtkDataSet*)>& f)
{
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(data))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it = vtk::TakeSmartPointer(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (auto* ds = vtkDataSet::SafeDownCast(it->GetCurrentDataObject()))
      {
        f(ds);
      }
    }
  }
  else if (auto* ds = vtkDataSet::SafeDownCast(data))
  {
    f(ds);
  }
}

/// A copy of @p data whose leaves are shallow copies: arrays added to them
/// do not reach @p data's leaves.
vtkSmartPointer<vtkDataObject> ShallowLeafCopy(vtkDataObject* data)
{
  vtkSmartPointer<vtkDataObject> copy = vtk::TakeSmartPointer(data->NewInstance());
  auto* composite = vtkCompositeDataSet::SafeDownCast(data);
  if (!composite)
  {
    copy->ShallowCopy(data);
    return copy;
  }
  auto* tree = vtkCompositeDataSet::SafeDownCast(copy);
  tree->CopyStructure(composite);
  vtkSmartPointer<vtkCompositeDataIterator> it = vtk::TakeSmartPointer(composite->NewIterator());
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    vtkDataObject* leaf = it->GetCurrentDataObject();
    vtkSmartPointer<vtkDataObject> leafCopy = vtk::TakeSmartPointer(leaf->NewInstance());
    leafCopy->ShallowCopy(leaf);
    tree->SetDataSet(it, leafCopy);
  }
  return copy;
}

vtkSmartPointer<vtkPolyData> MergedPolyData(vtkDataObject* data)
{
  auto merged = vtkSmartPointer<vtkPolyData>::New();
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(data))
  {
    vtkNew<vtkAppendPolyData> append;
    vtkSmartPointer<vtkCompositeDataIterator> it = vtk::TakeSmartPointer(composite->NewIterator());
    int inputs = 0;
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (auto* poly = vtkPolyData::SafeDownCast(it->GetCurrentDataObject()))
      {
        append->AddInputData(poly);
        ++inputs;
      }
    }
    if (inputs > 0)
    {
      append->Update();
      merged->ShallowCopy(append->GetOutput());
    }
  }
  else if (auto* poly = vtkPolyData::SafeDownCast(data))
  {
    merged->ShallowCopy(poly);
  }
  return merged;
}

/// Renders @p renderer offscreen at the options' size into the options' PNG.
std::string RenderToPNG(vtkRenderer* renderer, const PictureOptions& options)
{
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  if (renderer->GetUseDepthPeeling())
  {
    window->SetAlphaBitPlanes(1); // translucent surfaces
  }
  window->SetSize(options.Size[0], options.Size[1]);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> png;
  png->SetFileName(options.FileName.c_str());
  png->SetInputConnection(capture->GetOutputPort());
  png->Write();
  if (png->GetErrorCode())
  {
    return "could not write " + options.FileName;
  }
  return {};
}

/// A renderer with the pictures' background, the outline of @p domain (gray
/// @p gray, @p width pixels) and the title of @p options.
vtkSmartPointer<vtkRenderer> NewScene(
  vtkDataObject* domain, const PictureOptions& options, double gray, double width)
{
  vtkNew<vtkOutlineFilter> outline;
  outline->SetInputData(domain);
  vtkNew<vtkPolyDataMapper> outlineMapper;
  outlineMapper->SetInputConnection(outline->GetOutputPort());
  vtkNew<vtkActor> outlineActor;
  outlineActor->SetMapper(outlineMapper);
  outlineActor->GetProperty()->SetColor(gray, gray, gray);
  outlineActor->GetProperty()->SetLineWidth(width);
  vtkNew<vtkTextActor> title;
  title->SetInput(options.Title.c_str());
  title->GetTextProperty()->SetFontSize(20);
  title->GetTextProperty()->SetColor(1, 1, 1);
  title->SetDisplayPosition(16, options.Size[1] - 36);
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(0.11, 0.13, 0.17);
  renderer->AddActor(outlineActor);
  renderer->AddViewProp(title);
  return renderer;
}

}

void DataBounds(vtkDataObject* data, double b[6])
{
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(data))
  {
    composite->GetBounds(b);
  }
  else
  {
    vtkDataSet::SafeDownCast(data)->GetBounds(b);
  }
}

std::string RenderModeSlice(vtkDataObject* data, const PictureOptions& options)
{
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    return "no X display (DISPLAY is unset); run under 'xvfb-run -a' or pass --no-picture";
  }
  double b[6];
  DataBounds(data, b);
  const double center[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const int axis = options.SliceNormal - 'x';

  vtkNew<vtkPlane> plane;
  plane->SetOrigin(center);
  double normal[3] = { 0, 0, 0 };
  normal[axis] = 1.0;
  plane->SetNormal(normal);
  // thesis 6.4.1 / Fig. 6.6: red planar, green linear; neutral gray.
  vtkNew<vtkColorTransferFunction> colors;
  colors->SetColorSpaceToLab();
  colors->AddRGBPoint(-1.0, 0.80, 0.10, 0.12);
  colors->AddRGBPoint(0.0, 0.78, 0.78, 0.78);
  colors->AddRGBPoint(1.0, 0.10, 0.62, 0.20);
  // Below the noise the colors fade to dark gray: a blend from half the
  // threshold (all gray) to the threshold (all mode color), as direct RGB on
  // a copy of the data, which the slice interpolates smoothly.
  vtkSmartPointer<vtkDataObject> shown = data;
  bool anyBelow = false;
  if (options.SignificantDeviator > 0.0)
  {
    shown = ShallowLeafCopy(data);
    ForEachLeaf(shown, [&](vtkDataSet* ds) {
      vtkDataArray* mode = ds->GetPointData()->GetArray("Mode");
      vtkDataArray* magnitude = ds->GetPointData()->GetArray("DeviatorMagnitude");
      if (!mode || !magnitude)
      {
        return;
      }
      vtkNew<vtkUnsignedCharArray> rgb;
      rgb->SetName("ModeColors");
      rgb->SetNumberOfComponents(3);
      rgb->SetNumberOfTuples(mode->GetNumberOfTuples());
      const double gray[3] = { 0.30, 0.31, 0.33 };
      for (vtkIdType i = 0; i < mode->GetNumberOfTuples(); ++i)
      {
        const double m = mode->GetComponent(i, 0), d = magnitude->GetComponent(i, 0);
        const double w = std::isfinite(m) && std::isfinite(d)
          ? std::clamp(2.0 * d / options.SignificantDeviator - 1.0, 0.0, 1.0)
          : 0.0;
        anyBelow = anyBelow || w < 1.0;
        double c[3] = { gray[0], gray[1], gray[2] };
        if (w > 0.0)
        {
          colors->GetColor(std::clamp(m, -1.0, 1.0), c);
        }
        for (int k = 0; k < 3; ++k)
        {
          rgb->SetValue(3 * i + k, static_cast<unsigned char>(255.0 * (w * c[k] + (1.0 - w) * gray[k])));
        }
      }
      ds->GetPointData()->AddArray(rgb);
    });
    if (!anyBelow)
    {
      shown = data; // everything stands above the noise: the plain mode colors
    }
  }

  vtkNew<vtkCutter> slice;
  slice->SetInputData(shown);
  slice->SetCutFunction(plane);

  vtkNew<vtkCompositePolyDataMapper2> sliceMapper;
  sliceMapper->SetInputConnection(slice->GetOutputPort());
  sliceMapper->SetScalarModeToUsePointFieldData();
  sliceMapper->SelectColorArray(shown == data ? "Mode" : "ModeColors");
  sliceMapper->SetLookupTable(colors);
  if (shown != data)
  {
    sliceMapper->SetColorModeToDirectScalars();
  }
  sliceMapper->SetScalarRange(-1.0, 1.0);
  sliceMapper->SetInterpolateScalarsBeforeMapping(true);
  sliceMapper->ScalarVisibilityOn();
  vtkNew<vtkActor> sliceActor;
  sliceActor->SetMapper(sliceMapper);
  sliceActor->GetProperty()->SetAmbient(0.3);
  sliceActor->GetProperty()->SetDiffuse(0.7);


  vtkNew<vtkScalarBarActor> legend;
  legend->SetLookupTable(colors);
  legend->SetTitle("mode");
  legend->SetNumberOfLabels(5);
  legend->SetLabelFormat("%+.1f");
  legend->SetPosition(0.87, 0.12);
  legend->SetWidth(0.09);
  legend->SetHeight(0.72);
  legend->UnconstrainedFontSizeOn();
  legend->GetTitleTextProperty()->SetFontSize(18);
  legend->GetLabelTextProperty()->SetFontSize(14);

  vtkNew<vtkTextActor> key;
  key->SetInput(anyBelow
      ? "green: linear (+1)   gray: neutral (0)   red: planar (-1)   dark: below the noise"
      : "green: linear (+1)   gray: neutral (0)   red: planar (-1)");
  key->GetTextProperty()->SetFontSize(15);
  key->GetTextProperty()->SetColor(0.85, 0.85, 0.85);
  key->SetDisplayPosition(16, 14);

  vtkSmartPointer<vtkRenderer> renderer = NewScene(data, options, 0.9, 2.0);
  renderer->AddActor(sliceActor);
  renderer->AddViewProp(legend);
  renderer->AddViewProp(key);

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(center);
  double position[3] = { center[0], center[1], center[2] };
  position[axis] -= 1.0;
  if (axis == 0)
  {
    position[0] += 2.0; // look along -x
  }
  camera->SetPosition(position);
  camera->SetViewUp(axis == 2 ? 0.0 : 0.0, axis == 2 ? 1.0 : 0.0, axis == 2 ? 0.0 : 1.0);
  // Fit the slice's extent (with a margin, leaving room for the legend).
  camera->ParallelProjectionOn();
  renderer->ResetCamera();
  const int horizontal = axis == 0 ? 1 : 0, vertical = axis == 2 ? 1 : 2;
  const double w = b[2 * horizontal + 1] - b[2 * horizontal];
  const double h = b[2 * vertical + 1] - b[2 * vertical];
  const double aspect = 0.80 * options.Size[0] / double(options.Size[1]);
  camera->SetParallelScale(0.5 * 1.12 * std::max(h, w / aspect));
  double fp[3], pos[3];
  camera->GetFocalPoint(fp);
  camera->GetPosition(pos);
  // Shift the view so that the slice sits left of the legend.
  double right[3];
  const double* up = camera->GetViewUp();
  double dir[3] = { fp[0] - pos[0], fp[1] - pos[1], fp[2] - pos[2] };
  right[0] = dir[1] * up[2] - dir[2] * up[1];
  right[1] = dir[2] * up[0] - dir[0] * up[2];
  right[2] = dir[0] * up[1] - dir[1] * up[0];
  const double norm = std::sqrt(right[0] * right[0] + right[1] * right[1] + right[2] * right[2]);
  const double shift = 0.08 * camera->GetParallelScale() * options.Size[0] / options.Size[1];
  for (int c = 0; c < 3; ++c)
  {
    fp[c] += shift * right[c] / norm;
    pos[c] += shift * right[c] / norm;
  }
  camera->SetFocalPoint(fp);
  camera->SetPosition(pos);

  return RenderToPNG(renderer, options);
}

std::string RenderDegenerateCurves(vtkDataObject* curves, vtkDataObject* transitions,
  vtkDataObject* domain, const PictureOptions& options)
{
  return RenderNeutralSurface(nullptr, curves, transitions, domain, options);
}

std::string RenderNeutralSurface(vtkDataObject* neutral, vtkDataObject* curves,
  vtkDataObject* transitions, vtkDataObject* domain, const PictureOptions& options)
{
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    return "no X display (DISPLAY is unset); run under 'xvfb-run -a' or pass --no-picture";
  }
  vtkSmartPointer<vtkPolyData> lines = curves ? MergedPolyData(curves) : vtkSmartPointer<vtkPolyData>::New();
  vtkSmartPointer<vtkPolyData> points =
    transitions ? MergedPolyData(transitions) : vtkSmartPointer<vtkPolyData>::New();
  double b[6];
  DataBounds(domain, b);
  const double diagonal =
    std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));

  vtkNew<vtkDegenerateCurveTubes> tubes;
  tubes->SetInputData(lines);
  tubes->SetInputData(1, points);
  tubes->SetTubeRadius(0.003 * diagonal);
  vtkNew<vtkPolyDataMapper> tubeMapper;
  tubeMapper->SetInputConnection(tubes->GetOutputPort());
  tubeMapper->SetColorModeToDirectScalars();
  tubeMapper->ScalarVisibilityOn();
  vtkNew<vtkActor> tubeActor;
  tubeActor->SetMapper(tubeMapper);
  tubeActor->GetProperty()->SetSpecular(0.3);
  tubeActor->GetProperty()->SetSpecularPower(20);


  vtkSmartPointer<vtkRenderer> renderer = NewScene(domain, options, 0.85, 1.5);
  if (lines->GetNumberOfPoints() > 0)
  {
    renderer->AddActor(tubeActor);
  }
  vtkSmartPointer<vtkPolyData> surface = neutral ? MergedPolyData(neutral) : nullptr;
  if (surface && surface->GetNumberOfCells() > 0)
  {
    // Color: the trace (diverging, symmetric range) unless it is negligible
    // next to the magnitude (a mean |trace| under a tenth of the mean
    // magnitude: the numerical divergence of an incompressible flow's rate
    // of strain), then the magnitude. The ranges end at the 98th percentile,
    // so that a few extreme points (at walls, at a notch's tip) do not wash
    // out the rest of the surface.
    vtkDataArray* trace = surface->GetPointData()->GetArray("Trace");
    vtkDataArray* magnitude = surface->GetPointData()->GetArray("Magnitude");
    auto statistics = [](vtkDataArray* a, bool absolute, double& mean, double& low, double& high) {
      std::vector<double> v(static_cast<std::size_t>(a->GetNumberOfTuples()));
      double sum = 0.0;
      for (std::size_t i = 0; i < v.size(); ++i)
      {
        const double x = a->GetComponent(static_cast<vtkIdType>(i), 0);
        v[i] = absolute ? std::abs(x) : x;
        sum += v[i];
      }
      mean = v.empty() ? 0.0 : sum / static_cast<double>(v.size());
      low = v.empty() ? 0.0 : *std::min_element(v.begin(), v.end());
      high = 0.0;
      if (!v.empty())
      {
        auto k = v.begin() + static_cast<std::ptrdiff_t>(0.98 * static_cast<double>(v.size() - 1));
        std::nth_element(v.begin(), k, v.end());
        high = *k;
      }
    };
    double traceMean = 0.0, traceLow = 0.0, traceScale = 0.0;
    double magnitudeMean = 0.0, mg[2] = { 0, 1 };
    if (trace)
    {
      statistics(trace, true, traceMean, traceLow, traceScale);
    }
    if (magnitude)
    {
      statistics(magnitude, false, magnitudeMean, mg[0], mg[1]);
      mg[1] = std::max(mg[1], mg[0] + 1e-300);
    }
    const bool byTrace = trace && traceScale > 0.0 && traceMean > 0.1 * magnitudeMean;
    vtkNew<vtkColorTransferFunction> colors;
    if (byTrace)
    {
      colors->AddRGBPoint(-traceScale, 0.23, 0.30, 0.75);
      colors->AddRGBPoint(0.0, 0.87, 0.87, 0.87);
      colors->AddRGBPoint(traceScale, 0.71, 0.02, 0.15);
    }
    else
    {
      colors->AddRGBPoint(mg[0], 0.18, 0.30, 0.62);
      colors->AddRGBPoint(0.5 * (mg[0] + mg[1]), 0.55, 0.75, 0.85);
      colors->AddRGBPoint(mg[1], 0.98, 0.92, 0.55);
    }
    // Smoke-surface-like opacity: faint where the surface faces the viewer,
    // denser towards its silhouettes (opacity per point from |n . v|, as an
    // RGBA color so that the mapper blends it).
    vtkDataArray* normals = surface->GetPointData()->GetNormals();
    // The view direction of the camera set below (azimuth 30, elevation 25 from -y).
    const double az = 30.0 * std::acos(-1.0) / 180.0, el = 25.0 * std::acos(-1.0) / 180.0;
    const double eye[3] = { std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el) };
    vtkNew<vtkUnsignedCharArray> rgba;
    rgba->SetName("Colors");
    rgba->SetNumberOfComponents(4);
    rgba->SetNumberOfTuples(surface->GetNumberOfPoints());
    vtkDataArray* colorBy = byTrace ? trace : magnitude;
    for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
    {
      double rgb[3] = { 0.8, 0.8, 0.8 };
      if (colorBy)
      {
        colors->GetColor(colorBy->GetTuple1(i), rgb);
      }
      double facing = 0.5;
      if (normals)
      {
        const double* n = normals->GetTuple3(i);
        facing = std::abs(n[0] * eye[0] + n[1] * eye[1] + n[2] * eye[2]);
      }
      const double alpha = 0.18 + 0.55 * std::pow(1.0 - facing, 2.0);
      const unsigned char c4[4] = { static_cast<unsigned char>(255 * rgb[0]),
        static_cast<unsigned char>(255 * rgb[1]), static_cast<unsigned char>(255 * rgb[2]),
        static_cast<unsigned char>(255 * alpha) };
      rgba->SetTypedTuple(i, c4);
    }
    auto colored = vtkSmartPointer<vtkPolyData>::New();
    colored->ShallowCopy(surface);
    colored->GetPointData()->SetScalars(rgba);
    vtkNew<vtkPolyDataMapper> surfaceMapper;
    surfaceMapper->SetInputData(colored);
    surfaceMapper->SetColorModeToDirectScalars();
    surfaceMapper->ScalarVisibilityOn();
    vtkNew<vtkActor> surfaceActor;
    surfaceActor->SetMapper(surfaceMapper);
    surfaceActor->GetProperty()->SetOpacity(0.999); // translucent pass
    surfaceActor->GetProperty()->SetSpecular(0.2);
    surfaceActor->GetProperty()->SetSpecularPower(15);
    surfaceActor->ForceTranslucentOn();
    renderer->AddActor(surfaceActor);
    renderer->SetUseDepthPeeling(1);
    renderer->SetMaximumNumberOfPeels(8);
    renderer->SetOcclusionRatio(0.0);

    vtkNew<vtkScalarBarActor> bar;
    bar->SetLookupTable(colors);
    bar->SetTitle(byTrace ? "Trace" : "Magnitude");
    bar->SetNumberOfLabels(5);
    bar->SetMaximumWidthInPixels(90);
    bar->SetMaximumHeightInPixels(static_cast<int>(0.45 * options.Size[1]));
    bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    bar->GetPositionCoordinate()->SetValue(0.89, 0.08);
    bar->SetWidth(0.09);
    bar->SetHeight(0.45);
    bar->GetTitleTextProperty()->SetFontSize(14);
    bar->GetLabelTextProperty()->SetFontSize(12);
    bar->UnconstrainedFontSizeOn();
    renderer->AddViewProp(bar);
  }
  if (!options.Note.empty())
  {
    vtkNew<vtkTextActor> note;
    note->SetInput(options.Note.c_str());
    note->GetTextProperty()->SetFontSize(15);
    note->GetTextProperty()->SetColor(0.85, 0.85, 0.85);
    note->SetDisplayPosition(16, 14);
    renderer->AddViewProp(note);
  }
  const char* names[4] = { "linear wedge", "linear trisector", "planar wedge", "planar trisector" };
  for (int t = 0; t < 5 && lines->GetNumberOfPoints() > 0; ++t)
  {
    vtkNew<vtkTextActor> key;
    double rgb[3] = { 1, 1, 1 };
    if (t < 4)
    {
      vtkDegenerateCurves::GetDegenerateTypeColor(t, rgb);
    }
    key->SetInput(t < 4 ? names[t] : "o  transition point");
    key->GetTextProperty()->SetFontSize(16);
    key->GetTextProperty()->SetBold(1);
    key->GetTextProperty()->SetColor(rgb);
    key->GetTextProperty()->SetJustificationToRight();
    key->SetDisplayPosition(options.Size[0] - 16, options.Size[1] - 40 - 22 * t);
    renderer->AddViewProp(key);
  }

  vtkCamera* camera = renderer->GetActiveCamera();
  const double center[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  camera->SetFocalPoint(center);
  camera->SetPosition(center[0], center[1] - 1.0, center[2]);
  camera->SetViewUp(0, 0, 1);
  camera->Azimuth(30);
  camera->Elevation(25);
  // Without curves the view frames the surface (e.g. the small neutral
  // pieces around a notch), else the whole domain.
  double frame[6] = { b[0], b[1], b[2], b[3], b[4], b[5] };
  if (lines->GetNumberOfPoints() == 0 && surface && surface->GetNumberOfCells() > 0)
  {
    surface->GetBounds(frame);
  }
  renderer->ResetCamera(frame);
  camera->Zoom(1.05);

  return RenderToPNG(renderer, options);
}

//------------------------------------------------------------------------------
std::string RenderHyperstreamlines(vtkDataObject* lines, vtkDataObject* domain, int field,
  const PictureOptions& options)
{
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    return "no X display (DISPLAY is unset); run under 'xvfb-run -a' or pass --no-picture";
  }
  vtkSmartPointer<vtkPolyData> merged = MergedPolyData(lines);
  double b[6];
  DataBounds(domain, b);

  vtkNew<vtkHyperstreamlineTubes> tubes;
  tubes->SetInputData(merged);
  tubes->SetTubeShapeToSquare();
  tubes->Update();
  vtkPolyData* surface = tubes->GetOutput();
  // Color by the followed eigenvalue.
  double range[2] = { 0.0, 1.0 };
  if (vtkDataArray* values = surface->GetPointData()->GetArray("Eigenvalues"))
  {
    values->GetRange(range, field);
  }
  if (!(range[1] > range[0]))
  {
    range[1] = range[0] + 1.0;
  }
  vtkNew<vtkLookupTable> lut;
  lut->SetHueRange(0.667, 0.0);
  lut->SetTableRange(range);
  lut->SetVectorModeToComponent();
  lut->SetVectorComponent(field);
  lut->Build();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface);
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("Eigenvalues");
  mapper->SetLookupTable(lut);
  mapper->SetScalarRange(range);
  mapper->SetColorModeToMapScalars();
  mapper->ScalarVisibilityOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetSpecular(0.3);
  actor->GetProperty()->SetSpecularPower(20);


  vtkSmartPointer<vtkRenderer> renderer = NewScene(domain, options, 0.85, 1.5);
  if (surface->GetNumberOfPoints() > 0)
  {
    renderer->AddActor(actor);
  }
  static const char* names[3] = { "major eigenvalue", "medium eigenvalue", "minor eigenvalue" };
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(lut);
  bar->SetTitle(names[std::min(std::max(field, 0), 2)]);
  bar->SetNumberOfLabels(5);
  bar->SetWidth(0.08);
  bar->SetHeight(0.5);
  bar->SetPosition(0.9, 0.25);
  bar->GetTitleTextProperty()->SetFontSize(14);
  bar->GetLabelTextProperty()->SetFontSize(12);
  renderer->AddViewProp(bar);

  vtkCamera* camera = renderer->GetActiveCamera();
  const double center[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  camera->SetFocalPoint(center);
  camera->SetPosition(center[0], center[1] - 1.0, center[2]);
  camera->SetViewUp(0, 0, 1);
  camera->Azimuth(options.Azimuth);
  camera->Elevation(options.Elevation);
  renderer->ResetCamera(b);
  camera->Zoom(1.05);
  return RenderToPNG(renderer, options);
}

} // namespace tensorscope::cli

namespace tensorscope::cli
{

std::string RenderGlyphs(vtkDataObject* glyphs, vtkDataObject* domain, const PictureOptions& options)
{
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    return "no X display (DISPLAY is unset); run under 'xvfb-run -a' or pass --no-picture";
  }
  vtkSmartPointer<vtkPolyData> merged = MergedPolyData(glyphs);
  double b[6];
  DataBounds(domain, b);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(merged);
  mapper->SetColorModeToDirectScalars(); // GlyphColors
  mapper->ScalarVisibilityOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetSpecular(0.25);
  actor->GetProperty()->SetSpecularPower(30);
  vtkSmartPointer<vtkRenderer> renderer = NewScene(domain, options, 0.85, 1.5);
  if (merged->GetNumberOfPoints() > 0)
  {
    renderer->AddActor(actor);
  }
  // Color key: the glyph classes (Fig. 6.6 caption).
  vtkNew<vtkTextActor> key;
  key->SetInput("green: linear   red: planar   gray: neutral");
  key->GetTextProperty()->SetFontSize(16);
  key->GetTextProperty()->SetColor(0.9, 0.9, 0.9);
  key->SetDisplayPosition(16, 16);
  renderer->AddViewProp(key);
  // Look along the slice normal (the slice fills the picture), z or y up.
  const int axis = options.SliceNormal == 'x' ? 0 : (options.SliceNormal == 'z' ? 2 : 1);
  const double center[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  vtkCamera* camera = renderer->GetActiveCamera();
  double position[3] = { center[0], center[1], center[2] };
  position[axis] -= 1.0;
  camera->SetFocalPoint(center);
  camera->SetPosition(position);
  camera->SetViewUp(0, axis == 2 ? 1 : 0, axis == 2 ? 0 : 1);
  double sliceBounds[6] = { b[0], b[1], b[2], b[3], b[4], b[5] };
  sliceBounds[2 * axis] = sliceBounds[2 * axis + 1] = center[axis];
  renderer->ResetCamera(sliceBounds);
  camera->Zoom(1.1);
  return RenderToPNG(renderer, options);
}

} // namespace tensorscope::cli
