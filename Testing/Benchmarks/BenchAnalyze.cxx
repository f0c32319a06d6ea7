// The main job, `tensorscope analyze` with its defaults and no pictures,
// on the shared real data sets (TENSORSCOPE_DATA, default ../shared/data;
// skipped when absent) and on a noisy analytic flow of about 10^6
// tetrahedra (the Sullivan vortex at 56^3, 6 per voxel, with white noise of
// 1% of the RMS speed): wall time, curves (all and significant),
// neutral-surface triangles per crossed tetrahedron, megabytes written.
// Targets (issue #22): under 15 s for 10^6 tetrahedra on 2 cores, under 200
// MB written, at most 4 neutral-surface triangles per crossed tetrahedron.
//   BenchAnalyze [--benchmark_filter=...]
#include "tsAnalyzeJob.h"
#include "tsCommandLine.h"

#include "tsNoiseFloor.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSullivanVortexSource.h"
#include "vtkXMLImageDataWriter.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>

namespace
{
namespace fs = std::filesystem;

std::string DataFolder()
{
  const char* d = std::getenv("TENSORSCOPE_DATA");
  return std::string(d ? d : "../shared/data") + "/fields";
}

/// The noisy Sullivan vortex at 56^3, written once.
std::string NoisyFlow()
{
  const std::string file = (fs::temp_directory_path() / "tensorscope-bench-noisy-sullivan56.vti").string();
  if (fs::exists(file))
  {
    return file;
  }
  vtkNew<vtkSullivanVortexSource> source;
  source->SetDimensions(56, 56, 56);
  source->Update();
  vtkNew<vtkImageData> image;
  image->DeepCopy(source->GetOutput());
  vtkDataArray* u = image->GetPointData()->GetArray("Velocity");
  double sum = 0.0;
  for (vtkIdType i = 0; i < u->GetNumberOfTuples(); ++i)
  {
    double v[3];
    u->GetTuple(i, v);
    sum += v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  }
  const double sigma = 0.01 * std::sqrt(sum / double(u->GetNumberOfTuples())) / std::sqrt(3.0);
  for (vtkIdType i = 0; i < u->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      u->SetComponent(i, c, u->GetComponent(i, c) + sigma * tensorscope::noise::HashedNormal(i, c));
    }
  }
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(file.c_str());
  writer->SetDataModeToBinary();
  writer->Write();
  return file;
}

double Number(const std::string& text, const std::string& pattern)
{
  std::smatch m;
  return std::regex_search(text, m, std::regex(pattern)) ? std::stod(m[1]) : -1.0;
}

void Job(benchmark::State& state, const std::string& name)
{
  tensorscope::cli::AnalyzeOptions o;
  const std::string folder = DataFolder();
  if (name == "office")
  {
    o.Input = folder + "/office.binary.vtk";
  }
  else if (name == "disk_out_ref")
  {
    o.Input = folder + "/disk_out_ref.ex2";
  }
  else if (name == "notch")
  {
    o.Input = folder + "/notch_stress.vtk";
  }
  else if (name == "bluntfin")
  {
    o.Input = folder + "/bluntfinxyz.bin";
    o.Plot3DQ = folder + "/bluntfinq.bin";
  }
  else
  {
    o.Input = NoisyFlow();
  }
  if (!fs::exists(o.Input))
  {
    state.SkipWithError(("no " + o.Input).c_str());
    return;
  }
  o.OutputDirectory = (fs::temp_directory_path() / ("tensorscope-bench-" + name)).string();
  o.Picture = false;
  o.Quiet = true;
  std::string summary;
  for (auto _ : state)
  {
    fs::remove_all(o.OutputDirectory);
    std::ostringstream discard;
    auto* saved = std::cout.rdbuf(discard.rdbuf());
    const int status = tensorscope::cli::RunAnalyze(o);
    std::cout.rdbuf(saved);
    if (status != 0)
    {
      state.SkipWithError("tensorscope analyze failed");
      return;
    }
  }
  std::ifstream in(fs::path(o.OutputDirectory) / "summary.txt");
  summary.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  state.counters["curves"] = Number(summary, R"(degenerate curves:\s+\d+ significant \(significance >= [0-9.]+\) of (\d+))");
  state.counters["significant"] = Number(summary, R"(degenerate curves:\s+(\d+) significant)");
  state.counters["triangles"] = Number(summary, R"(neutral surface:\s+(\d+) triangles)");
  state.counters["crossed"] = Number(summary, R"(\((\d+) tetrahedra crossed\))");
  state.counters["MB"] = Number(summary, R"(output:\s+(\d+) MB written)");
  state.counters["width"] = Number(summary, R"(smoothing width ([0-9.]+) cells)");
}
} // namespace

int main(int argc, char** argv)
{
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE"))
  {
    vtkSMPTools::SetBackend("STDThread");
  }
  for (const char* name : { "noisy-sullivan-56", "office", "disk_out_ref", "notch", "bluntfin" })
  {
    benchmark::RegisterBenchmark(name, Job, std::string(name))
      ->Unit(benchmark::kSecond)
      ->Iterations(1)
      ->UseRealTime();
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
