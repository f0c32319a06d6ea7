#include "tsAnalyzeJob.h"

#include "tsAnalyzeSummary.h"
#include "tsAnalyzeSupport.h"
#include "tsPicture.h"
#include "tsProgressBar.h"
#include "tsReaders.h"

#include "vtkABCFlowSource.h"
#include "vtkBenardConvectionSource.h"
#include "vtkDegenerateCurves.h"
#include "vtkHyperstreamlines.h"
#include "vtkNeutralSurface.h"
#include "vtkRateOfStrainTensor.h"
#include "vtkSullivanVortexSource.h"
#include "vtkTensorInvariants.h"
#include "vtkTensorSmoothing.h"
#include "vtkTornadoSource.h"
#include "vtkTracelessSuperquadricGlyphs.h"
#include "vtkTracelessSurface.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkCompositeDataProbeFilter.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <vector>

namespace tensorscope::cli
{
namespace
{
namespace fs = std::filesystem;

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

/**
 * --mask ARRAY>VALUE: the analysed array becomes NaN (a missing value) at the
 * points where the point array ARRAY does not compare so with VALUE, in
 * every block of @p data. Returns the masked-out count, or -1 and
 * @p error when the rule or the array is wrong.
 */
long long ApplyMask(vtkDataObject* data, const std::string& rule, const ArrayChoice& array,
  std::string& error)
{
  const std::size_t at = rule.find_first_of("<>");
  const bool greater = rule[at] == '>';
  const bool orEqual = at + 1 < rule.size() && rule[at + 1] == '=';
  const std::string name = rule.substr(0, at);
  const std::string number = rule.substr(at + (orEqual ? 2 : 1));
  char* end = nullptr;
  const double threshold = std::strtod(number.c_str(), &end);
  if (name.empty() || number.empty() || end == number.c_str() || *end != '\0')
  {
    error = "--mask needs ARRAY>VALUE (or >=, <, <=) with a number, got '" + rule + "'";
    return -1;
  }
  if (array.Association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    error = "--mask works on point data, and '" + array.Name + "' is cell data";
    return -1;
  }
  long long masked = 0;
  ForEachDataSet(data, [&](vtkDataSet* ds) {
    if (!error.empty())
    {
      return;
    }
    vtkDataArray* mask = ds->GetPointData()->GetArray(name.c_str());
    vtkDataArray* field = ds->GetPointData()->GetArray(array.Name.c_str());
    if (!mask || !field)
    {
      error = "--mask: no point array named '" + name + "'; arrays: " + ListArrays(ds);
      return;
    }
    vtkSmartPointer<vtkDataArray> copy = vtk::TakeSmartPointer(field->NewInstance());
    copy->DeepCopy(field);
    for (vtkIdType i = 0; i < copy->GetNumberOfTuples(); ++i)
    {
      const double m = mask->GetComponent(i, 0);
      const bool inside = greater ? (orEqual ? m >= threshold : m > threshold)
                                  : (orEqual ? m <= threshold : m < threshold);
      if (!inside)
      {
        ++masked;
        for (int c = 0; c < copy->GetNumberOfComponents(); ++c)
        {
          copy->SetComponent(i, c, std::numeric_limits<double>::quiet_NaN());
        }
      }
    }
    ds->GetPointData()->AddArray(copy); // replaces the array of that name
  });
  return error.empty() ? masked : -1;
}

/// The tensors at a scale: the rate of strain of a velocity (its Gaussian
/// fit of SmoothingWidth cells) or a smoothed tensor, then the invariants.
struct TensorPipeline
{
  TensorPipeline(vtkDataObject* data, const ArrayChoice& array, bool velocity)
    : Velocity(velocity)
  {
    if (velocity)
    {
      this->Strain->SetInputData(data);
      this->Strain->SetInputArrayToProcess(0, 0, 0, array.Association, array.Name.c_str());
      this->TensorName = this->Strain->GetResultArrayName();
      this->Invariants->SetInputConnection(this->Strain->GetOutputPort());
    }
    else
    {
      this->Smoothing->SetInputData(data);
      this->Smoothing->SetInputArrayToProcess(0, 0, 0, array.Association, array.Name.c_str());
      this->Smoothing->SetStandardDeviation(0.0);
      this->TensorName = array.Name;
      this->Invariants->SetInputConnection(this->Smoothing->GetOutputPort());
    }
    this->Invariants->SetInputArrayToProcess(
      0, 0, 0, array.Association, this->TensorName.c_str());
  }
  void SetWidth(double width)
  {
    if (this->Velocity)
    {
      this->Strain->SetSmoothingWidth(width);
    }
    else
    {
      this->Smoothing->SetStandardDeviation(width);
    }
  }
  /// The tensors alone (what the curves need).
  vtkAlgorithm* Tensors()
  {
    return this->Velocity ? static_cast<vtkAlgorithm*>(this->Strain)
                          : static_cast<vtkAlgorithm*>(this->Smoothing);
  }

  bool Velocity;
  std::string TensorName;
  vtkNew<vtkRateOfStrainTensor> Strain;
  vtkNew<vtkTensorSmoothing> Smoothing;
  vtkNew<vtkTensorInvariants> Invariants;
};

/// The degenerate-curve filter with the job's options (noise, repairs).
void ConfigureCurves(vtkDegenerateCurves* curves, const AnalyzeOptions& o, double diagonal,
  const std::string& tensorName)
{
  curves->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, tensorName.c_str());
  curves->SetMinimumLength(o.MinCurveLength * diagonal);
  curves->SetMinimumStrength(o.MinCurveStrength);
  curves->SetMaximumGap(o.MaxCurveGap);
  curves->SetTripleDegenerateThreshold(o.TripleThreshold);
  curves->SetNoiseFloor(o.NoiseFloor);
  curves->SetMinimumSignalToNoise(o.SignalToNoise);
}

/// The field-data value @p name of the first leaf that has it (-1: none).
double FirstFieldValue(vtkDataObject* data, const char* name)
{
  double value = -1.0;
  ForEachDataSet(data, [&](vtkDataSet* ds) {
    vtkDataArray* a = ds->GetFieldData()->GetArray(name);
    if (value < 0.0 && a)
    {
      value = a->GetComponent(0, 0);
    }
  });
  return value;
}

/**
 * The share of the samples whose deviator (Frobenius norm) reaches
 * @p ratio times the noise floor (the option, else the tensors' field data
 * "NoiseFloor") at the tensors' present scale; 1 when no floor is known.
 */
double SignificantShare(vtkAlgorithm* tensors, const std::string& name, double requested,
  double ratio, ErrorCollector& errors)
{
  tensors->Update();
  if (!errors.Empty())
  {
    return 1.0;
  }
  vtkDataObject* data = tensors->GetOutputDataObject(0);
  const double floor = requested >= 0.0 ? requested : FirstFieldValue(data, "NoiseFloor");
  if (!(floor > 0.0))
  {
    return 1.0;
  }
  long long total = 0, above = 0;
  ForEachDataSet(data, [&](vtkDataSet* ds) {
    vtkDataArray* t = ds->GetPointData()->GetArray(name.c_str());
    const int nc = t ? t->GetNumberOfComponents() : 0;
    for (vtkIdType i = 0; (nc == 9 || nc == 6) && i < t->GetNumberOfTuples(); ++i)
    {
      double c[9];
      t->GetTuple(i, c);
      const double d[6] = { nc == 9 ? c[0] : c[0], nc == 9 ? c[4] : c[1], nc == 9 ? c[8] : c[2],
        nc == 9 ? 0.5 * (c[1] + c[3]) : c[3], nc == 9 ? 0.5 * (c[5] + c[7]) : c[4],
        nc == 9 ? 0.5 * (c[2] + c[6]) : c[5] };
      const double mean = (d[0] + d[1] + d[2]) / 3.0;
      const double norm = std::sqrt((d[0] - mean) * (d[0] - mean) + (d[1] - mean) * (d[1] - mean) +
        (d[2] - mean) * (d[2] - mean) + 2.0 * (d[3] * d[3] + d[4] * d[4] + d[5] * d[5]));
      if (std::isfinite(norm))
      {
        ++total;
        above += norm >= ratio * floor ? 1 : 0;
      }
    }
  });
  return total > 0 ? double(above) / double(total) : 1.0;
}

/// What a stage reports: its summary lines and the files it wrote.
struct StageResult
{
  std::string Summary;
  std::vector<std::string> Files;
  int Exit = 0; ///< nonzero: the job stops with this status
};

/// Writes @p data; a failure ends the job, a file over the budget is skipped.
bool Write(vtkDataObject* data, const AnalyzeOptions& o, const std::string& stem,
  ErrorCollector& errors, ProgressBar& progress, OutputBudget& budget, StageResult& stage)
{
  std::string failure;
  const std::string file = WriteXML(data, o.OutputDirectory, stem, errors, progress, budget, failure);
  if (!failure.empty())
  {
    std::cerr << "tensorscope: " << failure << "\n";
    stage.Exit = 1;
    return false;
  }
  if (!file.empty())
  {
    stage.Files.push_back(file);
  }
  return true;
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

  // ---- array, region of interest
  std::string problem;
  const std::string requested = o.Array.empty() && o.Input.empty() ? "Velocity" : o.Array;
  const ArrayChoice array = ChooseArray(first, requested, problem);
  if (array.Name.empty())
  {
    std::cerr << "tensorscope: " << problem << "\n";
    return 2;
  }
  const bool velocity = array.Components == 3;
  const bool pointTensors = array.Association == vtkDataObject::FIELD_ASSOCIATION_POINTS;
  long long masked = 0;
  if (!o.Mask.empty())
  {
    masked = ApplyMask(data, o.Mask, array, problem);
    if (masked < 0)
    {
      std::cerr << "tensorscope: " << problem << "\n";
      return 2;
    }
  }
  double b[6];
  DataBounds(data, b);
  const double diagonal = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
    (b[5] - b[4]) * (b[5] - b[4]));

  // ---- scale: the smoothing width (auto: the width of the most significant
  // curve length, widening only while that grows)
  TensorPipeline tensors(data, array, velocity);
  errors.Watch(tensors.Strain);
  errors.Watch(tensors.Smoothing);
  errors.Watch(tensors.Invariants);
  double width = o.SmoothingWidth;
  std::string scaleNote;
  // The curves of the chosen width, when the ladder computed them already.
  vtkSmartPointer<vtkDataObject> curveData, transitionData;
  double curveWidth = -1.0;
  auto keep = [&](vtkDegenerateCurves* trial, double w) {
    curveData = vtk::TakeSmartPointer(trial->GetOutputDataObject(0)->NewInstance());
    curveData->ShallowCopy(trial->GetOutputDataObject(0));
    transitionData = vtk::TakeSmartPointer(trial->GetOutputDataObject(1)->NewInstance());
    transitionData->ShallowCopy(trial->GetOutputDataObject(1));
    curveWidth = w;
  };
  if (width < 0.0)
  {
    if (!o.Curves || !pointTensors)
    {
      width = 0.0;
      scaleNote = "no smoothing (auto needs the degenerate curves of point data)";
    }
    else
    {
      // The native scale, unless the data needs smoothing: when less than
      // half of it stands above the noise, or nothing is significant there.
      const double share = SignificantShare(
        tensors.Tensors(), tensors.TensorName, o.NoiseFloor, o.SignalToNoise, errors);
      if (!errors.Empty())
      {
        std::cerr << "tensorscope: analysis failed:\n  " << errors.Text() << "\n";
        return 1;
      }
      std::ostringstream ladder;
      double bestLength = -1.0;
      int worse = 0;
      for (double w : { 0.0, 1.0, 2.0, 3.0, 4.0 })
      {
        tensors.SetWidth(w);
        vtkNew<vtkDegenerateCurves> trial;
        ConfigureCurves(trial, o, diagonal, tensors.TensorName);
        trial->SetMinimumSignificance(0.0); // every curve (the chosen width's are written)
        trial->SetInputConnection(tensors.Tensors()->GetOutputPort());
        errors.Watch(trial);
        progress.Watch(trial, "scale " + std::to_string(static_cast<int>(w)));
        trial->Update();
        progress.Done();
        if (!errors.Empty())
        {
          std::cerr << "tensorscope: choosing the scale failed:\n  " << errors.Text() << "\n";
          return 1;
        }
        const double length = SignificantLength(trial->GetOutputDataObject(0), o.MinSignificance);
        ladder << (w > 0.0 ? ", " : "") << static_cast<int>(w) << ": " << length;
        if (w == 0.0 && share >= 0.5 && length > 0.0)
        {
          width = 0.0;
          keep(trial, w);
          break; // the field stands above the noise and has significant curves
        }
        // A wider scale must add a tenth to be worth its blur; the ladder
        // stops two widths after the best one (but not before anything is
        // significant: noisy data may need several widths first).
        if (length > 1.1 * bestLength || (bestLength <= 0.0 && length > 0.0))
        {
          bestLength = length;
          width = w;
          worse = 0;
          keep(trial, w);
        }
        else if (bestLength > 0.0 && ++worse == 2)
        {
          break;
        }
      }
      width = std::max(width, 0.0);
      std::ostringstream note;
      note << "smoothing width " << width << " cells (auto: " << std::lround(100.0 * share)
           << "% of the samples above the noise at the native scale; significant curve length by width "
           << ladder.str() << ")";
      scaleNote = note.str();
    }
  }
  else
  {
    std::ostringstream note;
    note << "smoothing width " << width << " cells" << (width == 0.0 ? " (none)" : "");
    scaleNote = note.str();
  }
  tensors.SetWidth(width);
  progress.Watch(velocity ? static_cast<vtkAlgorithm*>(tensors.Strain)
                          : static_cast<vtkAlgorithm*>(tensors.Smoothing),
    velocity ? "rate of strain" : "tensors");
  progress.Watch(tensors.Invariants, "tensor invariants");
  tensors.Invariants->Update();
  progress.Done();
  vtkDataObject* result = tensors.Invariants->GetOutputDataObject(0);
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
  OutputBudget budget(o.MaxOutputMegabytes * 1e6);
  StageResult data0;
  if (!Write(result, o, "tensors", errors, progress, budget, data0))
  {
    return 1;
  }

  // ---- degenerate curves (thesis 6.2): all written, with their significance
  StageResult curveStage;
  const bool curves = o.Curves && pointTensors;
  if (curves)
  {
    if (curveWidth != width)
    {
      vtkNew<vtkDegenerateCurves> degenerate;
      ConfigureCurves(degenerate, o, diagonal, tensors.TensorName);
      degenerate->SetMinimumSignificance(0.0);
      degenerate->SetInputConnection(tensors.Invariants->GetOutputPort());
      errors.Watch(degenerate);
      progress.Watch(degenerate, "degenerate curves");
      degenerate->Update();
      progress.Done();
      if (!errors.Empty())
      {
        std::cerr << "tensorscope: degenerate curves failed:\n  " << errors.Text() << "\n";
        return 1;
      }
      keep(degenerate, width);
    }
    if (!Write(curveData, o, "degenerate-curves", errors, progress, budget, curveStage) ||
      !Write(transitionData, o, "transition-points", errors, progress, budget, curveStage))
    {
      return 1;
    }
    curveStage.Summary = SummarizeCurves(curveData, transitionData, o.MinSignificance);
  }
  else if (o.Curves)
  {
    curveStage.Summary =
      "degenerate curves:   skipped (they need point data; the tensors are cell data)\n";
  }
  // The noise floor the topology used (the curves' field data; else the tensors').
  double noiseFloor = o.NoiseFloor >= 0.0 ? o.NoiseFloor
    : curves ? FirstFieldValue(curveData.Get(), "NoiseFloor")
             : FirstFieldValue(result, "NoiseFloor");
  const double significantDeviator = noiseFloor > 0.0 ? o.SignalToNoise * noiseFloor : 0.0;

  // ---- neutral and traceless surfaces (thesis 2.2.1, 6.1.1), in the
  // significant region
  vtkNew<vtkNeutralSurface> neutral;
  vtkNew<vtkTracelessSurface> traceless;
  StageResult surfaceStage;
  std::string warning;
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
  bool neutralWritten = false;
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
      surfaceStage.Summary +=
        std::string(label) + "skipped (it needs point data; the tensors are cell data)\n";
      continue;
    }
    filter->SetInputConnection(tensors.Invariants->GetOutputPort());
    filter->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, tensors.TensorName.c_str());
    if (which == 0)
    {
      neutral->SetMinimumStrength(o.MinNeutralStrength);
      neutral->SetNoiseFloor(o.NoiseFloor);
      neutral->SetMinimumSignalToNoise(o.SignalToNoise);
    }
    else
    {
      traceless->SetMinimumSignalToNoise(o.SignalToNoise);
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
      surfaceStage.Summary += std::string(label) + "none (" +
        (colon == std::string::npos ? warning : warning.substr(colon + 2)) + ")\n";
      continue;
    }
    const std::size_t before = surfaceStage.Files.size();
    if (!Write(filter->GetOutputDataObject(0), o, which == 0 ? "neutral-surface" : "traceless-surface",
          errors, progress, budget, surfaceStage))
    {
      return 1;
    }
    neutralWritten = neutralWritten || (which == 0 && surfaceStage.Files.size() > before);
    std::string adaptive;
    if (which == 0)
    {
      // The adaptive A-patch subdivision (vtkNeutralSurface field data).
      double subdivided = 0.0, uncertified = 0.0, limited = 0.0, crossed = 0.0;
      ForEachDataSet(filter->GetOutputDataObject(0), [&](vtkDataSet* ds) {
        auto value = [&](const char* arrayName) {
          vtkDataArray* a = ds->GetFieldData()->GetArray(arrayName);
          return a ? a->GetComponent(0, 0) : 0.0;
        };
        subdivided += value("AdaptiveTetrahedra");
        uncertified += value("UncertifiedTetrahedra");
        limited += value("NoiseLimitedTetrahedra");
        crossed += value("CrossedTetrahedra");
      });
      std::ostringstream line;
      line << " (" << static_cast<long long>(crossed) << " tetrahedra crossed); A-patch subdivision: "
           << static_cast<long long>(subdivided) << " tetrahedra subdivided, "
           << static_cast<long long>(uncertified) << " uncertified, " << static_cast<long long>(limited)
           << " below the noise";
      adaptive = line.str();
    }
    surfaceStage.Summary += std::string(label) + counts + adaptive + "\n";
  }

  // ---- hyperstreamlines (thesis 6.3), evenly spaced (thesis 5.5.2)
  static const char* fieldNames[3] = { "major", "medium", "minor" };
  vtkNew<vtkHyperstreamlines> hyper;
  StageResult hyperStage;
  const bool lines = o.Hyperstreamlines >= 0 && pointTensors;
  if (lines)
  {
    hyper->SetInputConnection(tensors.Invariants->GetOutputPort());
    hyper->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, tensors.TensorName.c_str());
    hyper->SetEigenvectorField(o.Hyperstreamlines);
    hyper->SetSeedingModeToEvenlySpaced();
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
    if (!Write(hyper->GetOutputDataObject(0), o, "hyperstreamlines", errors, progress, budget,
          hyperStage))
    {
      return 1;
    }
    vtkIdType count = 0, points = 0, closedOrbits = 0;
    ForEachDataSet(hyper->GetOutputDataObject(0), [&](vtkDataSet* poly) {
      count += poly->GetNumberOfCells();
      points += poly->GetNumberOfPoints();
      if (vtkDataArray* closed = poly->GetCellData()->GetArray("Closed"))
      {
        for (vtkIdType c = 0; c < closed->GetNumberOfTuples(); ++c)
        {
          closedOrbits += closed->GetComponent(c, 0) != 0.0 ? 1 : 0;
        }
      }
    });
    std::ostringstream line;
    line << "hyperstreamlines:    " << count << " " << fieldNames[o.Hyperstreamlines]
         << " eigenvector lines (" << closedOrbits << " closed orbits), " << points
         << " points, separation " << o.Separation << " of the diagonal\n";
    hyperStage.Summary = line.str();
  }
  else if (o.Hyperstreamlines >= 0)
  {
    hyperStage.Summary =
      "hyperstreamlines:    skipped (they need point data; the tensors are cell data)\n";
  }

  // ---- traceless superquadric glyphs (thesis 6.3) on a regular grid of the
  // slice through the centre (vertical for the default normal y, Fig. 6.1b)
  vtkNew<vtkTracelessSuperquadricGlyphs> glyphs;
  StageResult glyphStage;
  const bool drawGlyphs = o.Glyphs && pointTensors;
  if (drawGlyphs)
  {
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
    probe->SetSourceConnection(tensors.Invariants->GetOutputPort());
    probe->Update();
    glyphs->SetInputConnection(probe->GetOutputPort());
    glyphs->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, tensors.TensorName.c_str());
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
    if (!Write(glyphs->GetOutputDataObject(0), o, "glyphs", errors, progress, budget, glyphStage))
    {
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
    glyphStage.Summary = line.str();
  }

  // ---- summary and the list of files
  std::string noise = SummarizeNoise(
    result, curves ? curveData.Get() : nullptr, significantDeviator, scaleNote);
  if (masked > 0)
  {
    noise += "region of interest:  " + o.Mask + " (" + std::to_string(masked) +
      " points masked out as missing values)\n";
  }
  std::string summary = Summarize(result, title, array, velocity) + noise + curveStage.Summary +
    surfaceStage.Summary + hyperStage.Summary + glyphStage.Summary;
  {
    std::ostringstream s;
    s << "output:              " << static_cast<long long>(budget.Used() / 1e6 + 0.5) << " MB written";
    if (budget.LimitBytes() > 0.0)
    {
      s << " (budget " << o.MaxOutputMegabytes << " MB)";
    }
    s << "\n";
    for (const std::string& skipped : budget.Skipped())
    {
      s << "skipped:             " << skipped
        << ": over the output budget; raise it with --max-output MB (0: no limit)\n";
    }
    summary += s.str();
  }
  std::ofstream(fs::path(o.OutputDirectory) / "summary.txt") << summary;
  std::cout << summary;
  for (const StageResult* stage : { &data0, &curveStage, &surfaceStage, &hyperStage, &glyphStage })
  {
    for (const std::string& file : stage->Files)
    {
      std::cout << "wrote:               " << file << "\n";
    }
  }

  // ---- pictures: the significant curves, the significant region
  if (o.Picture)
  {
    vtkSmartPointer<vtkPolyData> keptCurves, keptTransitions;
    if (curves)
    {
      SignificantCurves(curveData.Get(), transitionData.Get(),
        o.MinSignificance, keptCurves, keptTransitions);
    }
    // Transition points drawn while they stay readable.
    constexpr vtkIdType readableTransitions = 300;
    const bool drawTransitions = keptTransitions && keptTransitions->GetNumberOfPoints() <= readableTransitions;
    PictureOptions picture;
    picture.FileName = (fs::path(o.OutputDirectory) / "analysis.png").string();
    picture.Size = o.PictureSize;
    picture.SliceNormal = o.SliceNormal;
    picture.SignificantDeviator = significantDeviator;
    picture.Title = title + ": rate-of-strain mode, slice normal to " + o.SliceNormal;
    if (!velocity)
    {
      picture.Title =
        title + ": tensor mode of '" + array.Name + "', slice normal to " + o.SliceNormal;
    }
    const std::string sliceFailure = RenderModeSlice(result, picture);
    if (!sliceFailure.empty())
    {
      std::cerr << "tensorscope: no picture: " << sliceFailure << "\n";
      return 1;
    }
    std::cout << "wrote:               " << picture.FileName << "\n";
    picture.SignificantDeviator = 0.0;
    if (curves)
    {
      std::ostringstream note;
      note << keptCurves->GetNumberOfCells() << " significant curves (of "
           << vtkDataSet::SafeDownCast(FirstDataSet(curveData.Get()))->GetNumberOfCells()
           << ")";
      if (!drawTransitions)
      {
        note << "; " << keptTransitions->GetNumberOfPoints() << " transition points not drawn";
      }
      picture.Note = note.str();
      picture.FileName = (fs::path(o.OutputDirectory) / "degenerate-curves.png").string();
      picture.Title = title + ": degenerate curves of the " +
        (velocity ? std::string("rate of strain") : "tensor '" + array.Name + "'");
      const std::string curveFailure = RenderDegenerateCurves(
        keptCurves, drawTransitions ? keptTransitions.Get() : nullptr, result, picture);
      if (!curveFailure.empty())
      {
        std::cerr << "tensorscope: no picture: " << curveFailure << "\n";
        return 1;
      }
      std::cout << "wrote:               " << picture.FileName << "\n";
    }
    if (neutralWritten)
    {
      picture.FileName = (fs::path(o.OutputDirectory) / "neutral-surface.png").string();
      // Short: the curves' color key shares the top right corner.
      picture.Title = title + ": neutral surface" + (curves ? " + degenerate curves" : "") +
        (velocity ? std::string() : " of '" + array.Name + "'");
      const std::string neutralFailure = RenderNeutralSurface(neutral->GetOutputDataObject(0),
        curves ? keptCurves.Get() : nullptr,
        curves && drawTransitions ? keptTransitions.Get() : nullptr, result, picture);
      if (!neutralFailure.empty())
      {
        std::cerr << "tensorscope: no picture: " << neutralFailure << "\n";
        return 1;
      }
      std::cout << "wrote:               " << picture.FileName << "\n";
    }
    picture.Note.clear();
    if (lines)
    {
      picture.FileName = (fs::path(o.OutputDirectory) / "hyperstreamlines.png").string();
      picture.Title = title + ": " + fieldNames[o.Hyperstreamlines] + " hyperstreamlines of the " +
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
