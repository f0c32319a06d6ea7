#include "vtkHyperstreamlineTubes.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkHyperstreamlineTubes);

//------------------------------------------------------------------------------
vtkHyperstreamlineTubes::vtkHyperstreamlineTubes() = default;

//------------------------------------------------------------------------------
void vtkHyperstreamlineTubes::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TubeShape: " << (this->TubeShape == SQUARE ? "Square" : "Elliptical") << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "NumberOfSides: " << this->NumberOfSides << "\n";
  os << indent << "MinimumRadiusFactor: " << this->MinimumRadiusFactor << "\n";
  os << indent << "Tapering: " << this->Tapering << "\n";
  os << indent << "TaperLength: " << this->TaperLength << "\n";
  os << indent << "Capping: " << this->Capping << "\n";
}

//------------------------------------------------------------------------------
int vtkHyperstreamlineTubes::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkHyperstreamlineTubes::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Hyperstreamline tubes: the input must be vtkHyperstreamlines' output.");
    return 0;
  }
  if (input->GetNumberOfLines() == 0)
  {
    return 1; // no lines: nothing to draw
  }
  vtkPointData* pd = input->GetPointData();
  vtkDataArray* tangent = pd->GetArray("Tangent");
  vtkDataArray* e1 = pd->GetArray("TransverseEigenvector1");
  vtkDataArray* e2 = pd->GetArray("TransverseEigenvector2");
  vtkDataArray* lambda = pd->GetArray("TransverseEigenvalues");
  if (!tangent || !e1 || !e2 || !lambda || tangent->GetNumberOfComponents() != 3 ||
    e1->GetNumberOfComponents() != 3 || e2->GetNumberOfComponents() != 3 ||
    lambda->GetNumberOfComponents() != 2)
  {
    vtkErrorMacro("Hyperstreamline tubes: the input lacks the point arrays \"Tangent\", "
                  "\"TransverseEigenvector1\", \"TransverseEigenvector2\" and "
                  "\"TransverseEigenvalues\"; connect vtkHyperstreamlines' output.");
    return 0;
  }
  double radius = this->Radius;
  if (radius <= 0.0)
  {
    vtkDataArray* separation = input->GetFieldData()->GetArray("SeparationDistance");
    const double d = separation ? separation->GetComponent(0, 0) : 0.0;
    radius = d > 0.0 ? 0.2 * d : 0.005 * (input->GetLength() > 0 ? input->GetLength() : 1.0);
  }
  double maxLambda = 0.0;
  for (vtkIdType i = 0; i < lambda->GetNumberOfTuples(); ++i)
  {
    maxLambda = std::max(
      { maxLambda, std::abs(lambda->GetComponent(i, 0)), std::abs(lambda->GetComponent(i, 1)) });
  }
  const bool square = this->TubeShape == SQUARE;
  const int sides = square ? 4 : this->NumberOfSides;
  // Square: two vertices per face corner (flat faces); ellipse: one per side.
  const int ring = square ? 8 : sides;

  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  vtkNew<vtkCellArray> polys;
  vtkPointData* outPD = output->GetPointData();
  vtkCellData* outCD = output->GetCellData();
  outPD->CopyAllocate(pd);
  outCD->CopyAllocate(input->GetCellData());

  vtkCellArray* lines = input->GetLines();
  vtkIdType cellId = input->GetNumberOfVerts(); // line cells follow the vertices
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  auto get3 = [](vtkDataArray* a, vtkIdType i, double v[3]) { a->GetTuple(i, v); };
  for (lines->InitTraversal(); lines->GetNextCell(npts, ids); ++cellId)
  {
    if (npts < 2)
    {
      continue;
    }
    // Arc length along this polyline (for tapering).
    std::vector<double> s(npts, 0.0);
    for (vtkIdType i = 1; i < npts; ++i)
    {
      double a[3], b[3];
      input->GetPoint(ids[i - 1], a);
      input->GetPoint(ids[i], b);
      s[i] = s[i - 1] +
        std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
          (a[2] - b[2]) * (a[2] - b[2]));
    }
    const vtkIdType first = points->GetNumberOfPoints();
    for (vtkIdType i = 0; i < npts; ++i)
    {
      double p[3], u[3], v[3];
      input->GetPoint(ids[i], p);
      get3(e1, ids[i], u);
      get3(e2, ids[i], v);
      double a = radius, b = radius;
      if (!square)
      {
        const double scale = maxLambda > 0.0 ? radius / maxLambda : 0.0;
        const double floor = this->MinimumRadiusFactor * radius;
        a = std::max(floor, scale * std::abs(lambda->GetComponent(ids[i], 0)));
        b = std::max(floor, scale * std::abs(lambda->GetComponent(ids[i], 1)));
        a = std::max(a, 1e-6 * radius);
        b = std::max(b, 1e-6 * radius);
      }
      if (this->Tapering && this->TaperLength > 0.0)
      {
        const double d = std::min(s[i], s[npts - 1] - s[i]) / (this->TaperLength * radius);
        const double f = std::sqrt(std::min(1.0, std::max(d, 0.0)));
        a *= std::max(f, 1e-3);
        b *= std::max(f, 1e-3);
      }
      auto add = [&](double cu, double cv, double nu, double nv) {
        double x[3], n[3];
        for (int k = 0; k < 3; ++k)
        {
          x[k] = p[k] + cu * u[k] + cv * v[k];
          n[k] = nu * u[k] + nv * v[k];
        }
        const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (len > 0.0)
        {
          n[0] /= len, n[1] /= len, n[2] /= len;
        }
        const vtkIdType id = points->InsertNextPoint(x);
        normals->InsertNextTuple(n);
        outPD->CopyData(pd, ids[i], id);
      };
      if (square)
      {
        // Faces normal to +u, +v, -u, -v; corners (+-a, +-b).
        static const double corners[5][2] = { { 1, -1 }, { 1, 1 }, { -1, 1 }, { -1, -1 },
          { 1, -1 } };
        static const double faceNormals[4][2] = { { 1, 0 }, { 0, 1 }, { -1, 0 }, { 0, -1 } };
        for (int f = 0; f < 4; ++f)
        {
          add(a * corners[f][0], b * corners[f][1], faceNormals[f][0], faceNormals[f][1]);
          add(a * corners[f + 1][0], b * corners[f + 1][1], faceNormals[f][0], faceNormals[f][1]);
        }
      }
      else
      {
        for (int k = 0; k < sides; ++k)
        {
          const double t = 2.0 * 3.14159265358979323846 * k / sides;
          add(a * std::cos(t), b * std::sin(t), std::cos(t) / a, std::sin(t) / b);
        }
      }
    }
    // Side faces (quads), counter-clockwise seen from outside: (T, E1, E2) is
    // right-handed, so the rings run counter-clockwise about the tangent.
    for (vtkIdType i = 0; i + 1 < npts; ++i)
    {
      const vtkIdType r0 = first + i * ring, r1 = first + (i + 1) * ring;
      for (int k = 0; k < sides; ++k)
      {
        vtkIdType q[4];
        if (square)
        {
          q[0] = r0 + 2 * k;
          q[1] = r0 + 2 * k + 1;
          q[2] = r1 + 2 * k + 1;
          q[3] = r1 + 2 * k;
        }
        else
        {
          const int k1 = (k + 1) % sides;
          q[0] = r0 + k;
          q[1] = r0 + k1;
          q[2] = r1 + k1;
          q[3] = r1 + k;
        }
        const vtkIdType face = polys->InsertNextCell(4, q);
        outCD->CopyData(input->GetCellData(), cellId, face);
      }
    }
    if (this->Capping)
    {
      for (int end = 0; end < 2; ++end)
      {
        const vtkIdType i = end == 0 ? 0 : npts - 1;
        double t[3];
        get3(tangent, ids[i], t);
        const double sign = end == 0 ? -1.0 : 1.0;
        const vtkIdType r = first + i * ring;
        std::vector<vtkIdType> cap;
        // Own vertices with the cap's normal.
        for (int k = 0; k < sides; ++k)
        {
          double x[3];
          points->GetPoint(r + (square ? 2 * k : k), x);
          const vtkIdType id = points->InsertNextPoint(x);
          normals->InsertNextTuple3(sign * t[0], sign * t[1], sign * t[2]);
          outPD->CopyData(pd, ids[i], id);
          cap.push_back(id);
        }
        if (end == 0)
        {
          std::reverse(cap.begin(), cap.end());
        }
        const vtkIdType face = polys->InsertNextCell(static_cast<vtkIdType>(cap.size()), cap.data());
        outCD->CopyData(input->GetCellData(), cellId, face);
      }
    }
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  outPD->SetNormals(normals);
  output->Squeeze();
  return 1;
}
