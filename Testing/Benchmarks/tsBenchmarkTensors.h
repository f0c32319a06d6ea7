// Shared benchmark input: random symmetric tensors at random points.
#ifndef tsBenchmarkTensors_h
#define tsBenchmarkTensors_h

#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <map>
#include <random>

namespace tsbench
{
/// @p n random symmetric tensors (Gaussian components, "Tensor", the active
/// tensors) at random points in a 100^3 box; fixed seed, cached per @p n.
inline vtkPolyData* RandomTensorPoints(vtkIdType n)
{
  static std::map<vtkIdType, vtkSmartPointer<vtkPolyData>> cache;
  auto& pd = cache[n];
  if (!pd)
  {
    std::mt19937_64 rng(42);
    std::normal_distribution<double> g(0.0, 1.0);
    std::uniform_real_distribution<double> u(0.0, 100.0);
    pd = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    points->SetNumberOfPoints(n);
    vtkNew<vtkDoubleArray> t;
    t->SetName("Tensor");
    t->SetNumberOfComponents(9);
    t->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      points->SetPoint(i, u(rng), u(rng), u(rng));
      const double a = g(rng), b = g(rng), c = g(rng), d = g(rng), e = g(rng), f = g(rng);
      const double m[9] = { a, d, f, d, b, e, f, e, c };
      t->SetTuple(i, m);
    }
    pd->SetPoints(points);
    pd->GetPointData()->SetTensors(t);
  }
  return pd;
}
} // namespace tsbench

#endif
