// N-RoSy LIC (issue #9, thesis Table 4.1 on the CPU): vtkNRoSyLIC2D on one
// 512^2 planar field (the Fig. 4.1 design of tsNRoSyLICPicture.h) for
// N = 2, 3, 4, 6; ours (member-field decomposition, 4.1) with one kernel per
// pixel and with fast LIC (streamline reuse), against the naive N-RoSy LIC
// (4.2) in the same run; kernel 20 px, step 0.5 px; 1 and 2 threads. After
// the runs it prints the table of times and ratios naive / ours.
//   BenchNRoSyLIC [--benchmark_filter=...]
#include "tsNRoSyLICPicture.h"
#include "vtkNRoSyLIC2D.h"

#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <tuple>

namespace
{
enum Method
{
  Ours = 0,
  OursFast = 1,
  Naive = 2
};
const char* const MethodNames[] = { "ours", "ours+fastLIC", "naive" };

vtkSmartPointer<vtkImageData> Field(int n, int size)
{
  static std::map<std::pair<int, int>, vtkSmartPointer<vtkImageData>> cache;
  auto& image = cache[{ n, size }];
  if (!image)
  {
    const tensorscope::RoSyImage f = tensorscope::SampleBasisField(tensorscope::Figure41Design(), n, size);
    image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(size, size, 1);
    image->SetOrigin(-1, -1, 0);
    image->SetSpacing(2.0 / (size - 1), 2.0 / (size - 1), 1);
    vtkNew<vtkDoubleArray> v;
    v->SetName("member");
    v->SetNumberOfComponents(3);
    v->SetNumberOfTuples(size * size);
    for (int i = 0; i < size * size; ++i)
    {
      const Eigen::Vector2d m = tensorscope::MemberOf(std::complex<double>(f.W[i].real(), f.W[i].imag()), n, 0);
      v->SetTuple3(i, m.x(), m.y(), 0);
    }
    image->GetPointData()->SetVectors(v);
  }
  return image;
}

std::map<std::tuple<int, int, int>, double> Seconds; // (N, threads, method)

void NRoSyLIC(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  const int method = static_cast<int>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  vtkSMPTools::Initialize(threads);
  vtkImageData* input = Field(n, 512);
  for (auto _ : state)
  {
    vtkNew<vtkNRoSyLIC2D> lic;
    lic->SetInputData(input);
    lic->SetOrder(n);
    lic->SetKernelLength(20.0);
    lic->SetStepSize(0.5);
    lic->SetNaive(method == Naive);
    lic->SetFastLIC(method == OursFast);
    lic->Update();
    benchmark::DoNotOptimize(lic->GetOutput()->GetPointData()->GetScalars());
  }
  state.SetLabel(std::string(MethodNames[method]) + ", N=" + std::to_string(n) + ", " + std::to_string(threads) +
    " thread(s)");
}

class TableReporter : public benchmark::ConsoleReporter
{
public:
  void ReportRuns(const std::vector<Run>& runs) override
  {
    benchmark::ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs)
    {
      int n = 0, m = 0, t = 0;
      if (std::sscanf(r.benchmark_name().c_str(), "NRoSyLIC/%d/%d/%d", &n, &m, &t) == 3 && r.iterations > 0)
      {
        Seconds[{ n, t, m }] = r.GetAdjustedRealTime() / 1e3; // ms -> s
      }
    }
  }
};
} // namespace

BENCHMARK(NRoSyLIC)
  ->ArgsProduct({ { 2, 3, 4, 6 }, { Ours, OursFast, Naive }, { 1, 2 } })
  ->Unit(benchmark::kMillisecond)
  ->Iterations(1)
  ->UseRealTime();

int main(int argc, char** argv)
{
  vtkSMPTools::SetBackend("STDThread");
  benchmark::Initialize(&argc, argv);
  TableReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\n512^2, kernel 20 px, step 0.5 px (wall seconds)\n");
  std::printf(" N thr     ours  ours+fast    naive  naive/ours  naive/ours+fast\n");
  for (int n : { 2, 3, 4, 6 })
  {
    for (int t : { 1, 2 })
    {
      if (!Seconds.count({ n, t, Ours }) || !Seconds.count({ n, t, OursFast }) || !Seconds.count({ n, t, Naive }))
      {
        continue;
      }
      const double a = Seconds[{ n, t, Ours }], b = Seconds[{ n, t, OursFast }], c = Seconds[{ n, t, Naive }];
      std::printf("%2d %3d %8.3f %10.3f %8.3f %11.2f %16.2f\n", n, t, a, b, c, c / a, c / b);
    }
  }
  benchmark::Shutdown();
  return 0;
}
