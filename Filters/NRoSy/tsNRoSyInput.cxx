#include "tsNRoSyInput.h"

#include "tsFilterSupport.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkSMPTools.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace tensorscope
{

void SMPFor::operator()(int begin, int end, const std::function<void(int, int)>& f) const
{
  vtkSMPTools::For(begin, end, [&](vtkIdType b, vtkIdType e) { f(static_cast<int>(b), static_cast<int>(e)); });
}

std::vector<tensorscope::RoSySingularity> FindSingularitiesParallel(const NRoSyInput& in)
{
  return tensorscope::FindSingularities(in.Mesh, in.Frames, in.Field, nullptr, SMPFor());
}

namespace
{
/// Copies the triangles of a cell array of fixed size 3 (connectivity
/// array @p conn), in parallel.
template <class ArrayT>
void CopyTriangles(ArrayT* conn, tensorscope::LargeVector<std::array<int, 3>>& tris)
{
  const auto* ids = conn->GetPointer(0);
  vtkSMPTools::For(0, static_cast<vtkIdType>(tris.size()), [&](vtkIdType b, vtkIdType e) {
    for (vtkIdType t = b; t < e; ++t)
      tris[t] = { static_cast<int>(ids[3 * t]), static_cast<int>(ids[3 * t + 1]), static_cast<int>(ids[3 * t + 2]) };
  });
}
} // namespace

std::string TrianglesFromPolyData(vtkPolyData* input, tensorscope::TriangleMesh& mesh)
{
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return "the input has no points";
  }
  if (input->GetNumberOfVerts() > 0 || input->GetNumberOfLines() > 0 || input->GetNumberOfStrips() > 0)
  {
    return "the input has vertex, line or strip cells; N-RoSy filters need a surface of triangles only "
           "(apply vtkTriangleFilter)";
  }
  vtkCellArray* polys = input->GetPolys();
  if (!polys || polys->GetNumberOfCells() == 0)
  {
    return "the input has no triangles";
  }
  const vtkIdType np = input->GetNumberOfPoints();
  mesh.Points.resize(np);
  // Points in parallel (a double array read directly); the first non-finite
  // point is reported.
  vtkDataArray* coords = input->GetPoints()->GetData();
  vtkDoubleArray* doubles = vtkDoubleArray::FastDownCast(coords);
  std::atomic<vtkIdType> firstBad{ np };
  vtkSMPTools::For(0, np, [&](vtkIdType b, vtkIdType e) {
    vtkIdType bad = np;
    for (vtkIdType i = b; i < e; ++i)
    {
      double p[3];
      if (doubles && doubles->GetNumberOfComponents() == 3)
      {
        const double* q = doubles->GetPointer(3 * i);
        p[0] = q[0];
        p[1] = q[1];
        p[2] = q[2];
      }
      else
      {
        coords->GetTuple(i, p);
      }
      mesh.Points[i] = Eigen::Vector3d(p[0], p[1], p[2]);
      if (bad == np && !mesh.Points[i].allFinite())
      {
        bad = i;
      }
    }
    vtkIdType current = firstBad.load();
    while (bad < current && !firstBad.compare_exchange_weak(current, bad))
    {
    }
  });
  if (firstBad < np)
  {
    return "point " + std::to_string(firstBad.load()) + " has a NaN or Inf coordinate";
  }
  const vtkIdType nc = polys->GetNumberOfCells();
  if (polys->IsHomogeneous() == 3)
  {
    // All triangles: the connectivity array is the triangle list.
    mesh.Triangles.resize(nc);
    if (polys->IsStorage64Bit())
      CopyTriangles(polys->GetConnectivityArray64(), mesh.Triangles);
    else
      CopyTriangles(polys->GetConnectivityArray32(), mesh.Triangles);
    return {};
  }
  mesh.Triangles.clear();
  mesh.Triangles.reserve(nc);
  auto it = vtk::TakeSmartPointer(polys->NewIterator());
  vtkIdType cell = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cell)
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    if (n != 3)
    {
      return "cell " + std::to_string(cell) + " has " + std::to_string(n) +
        " points; N-RoSy filters need triangles (apply vtkTriangleFilter)";
    }
    mesh.Triangles.push_back({ static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]) });
  }
  return {};
}

std::string MeshFromPolyData(vtkPolyData* input, tensorscope::TriangleMesh& mesh)
{
  const std::string problem = TrianglesFromPolyData(input, mesh);
  if (!problem.empty())
  {
    return problem;
  }
  return mesh.Build(1e-12, SMPFor());
}

std::string ResolveOrder(int order, vtkDataObject* input, int& n)
{
  n = order;
  if (order < 0)
  {
    return "the order N is " + std::to_string(order) + "; it must be at least 1";
  }
  if (order == 0)
  {
    vtkDataArray* a = input && input->GetFieldData()
      ? vtkDataArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("RoSyOrder"))
      : nullptr;
    if (!a || a->GetNumberOfTuples() < 1)
    {
      return "the order N is 0 (take it from the input) but the input has no field data \"RoSyOrder\"; "
             "set Order to N >= 1";
    }
    n = static_cast<int>(a->GetTuple1(0));
    if (n < 1)
    {
      return "the input's field data \"RoSyOrder\" is " + std::to_string(n) + "; N must be at least 1";
    }
  }
  return {};
}

std::string PrepareNRoSyInput(
  vtkAlgorithm* self, vtkDataArray* selected, int association, vtkPolyData* input, int order, NRoSyInput& out)
{
  std::string problem = ResolveOrder(order, input, out.Field.N);
  if (!problem.empty())
  {
    return problem;
  }
  const bool reuse = out.MeshReady && input && input->GetPoints() == out.PointsObject &&
    input->GetPolys() == out.PolysObject && input->GetPoints()->GetMTime() == out.PointsTime &&
    input->GetPolys()->GetMTime() == out.PolysTime && input->GetNumberOfVerts() == 0 &&
    input->GetNumberOfLines() == 0 && input->GetNumberOfStrips() == 0;
  if (!reuse)
  {
    out.MeshReady = false;
    problem = MeshFromPolyData(input, out.Mesh);
    if (!problem.empty())
    {
      return problem;
    }
  }
  static const int three[] = { 3, 0 };
  std::string name;
  vtkDataArray* array = ResolveInputArray(self, 0, selected, input, three, association, name);
  if (array && association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    return "the field " + name + " is cell data; N-RoSy fields are vertex-based point arrays";
  }
  problem = CheckArray(array, name, "point", three);
  if (problem.empty())
  {
    problem = CheckFinite(array, name);
  }
  if (!problem.empty())
  {
    return problem;
  }
  out.ArrayName = name;
  if (!reuse)
  {
    out.Frames.Build(out.Mesh, SMPFor());
    out.PointsObject = input->GetPoints();
    out.PolysObject = input->GetPolys();
    out.PointsTime = input->GetPoints()->GetMTime();
    out.PolysTime = input->GetPolys()->GetMTime();
    out.MeshReady = true;
  }
  // Representation vectors straight from the array (no copy of the
  // members), in parallel.
  const int np = out.Mesh.NumberOfPoints();
  const int n = out.Field.N;
  out.Field.W.resize(np);
  vtkDoubleArray* doubles = vtkDoubleArray::FastDownCast(array);
  std::atomic<int> zeros{ 0 };
  SMPFor()(0, np, [&](int b, int e) {
    int local = 0;
    for (int i = b; i < e; ++i)
    {
      Eigen::Vector3d m;
      if (doubles)
      {
        const double* q = doubles->GetPointer(3 * static_cast<vtkIdType>(i));
        m = Eigen::Vector3d(q[0], q[1], q[2]);
      }
      else
      {
        double v[3];
        array->GetTuple(i, v);
        m = Eigen::Vector3d(v[0], v[1], v[2]);
      }
      if (out.Frames.ToFrame(i, m).norm() == 0.0)
      {
        ++local;
      }
      out.Field.W[i] = tensorscope::RoSyField::RepresentationAt(out.Frames, i, m, n);
    }
    zeros += local;
  });
  out.ZeroVectors = zeros;
  return {};
}

namespace
{
vtkSmartPointer<vtkPolyData> ReadOFF(const std::string& path, std::string& error)
{
  std::ifstream in(path);
  if (!in)
  {
    error = "cannot open " + path;
    return nullptr;
  }
  // Tokens without comments.
  std::stringstream body;
  std::string line;
  while (std::getline(in, line))
  {
    const auto hash = line.find('#');
    if (hash != std::string::npos)
      line.erase(hash);
    body << line << '\n';
  }
  std::string magic;
  body >> magic;
  if (magic != "OFF")
  {
    error = path + " is not an OFF file (no OFF header)";
    return nullptr;
  }
  long nv = -1, nf = -1, ne = -1;
  body >> nv >> nf >> ne;
  if (!body || nv < 0 || nf < 0)
  {
    error = path + ": bad OFF counts";
    return nullptr;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nv);
  for (long i = 0; i < nv; ++i)
  {
    double p[3];
    body >> p[0] >> p[1] >> p[2];
    points->SetPoint(i, p);
  }
  vtkNew<vtkCellArray> polys;
  for (long f = 0; f < nf; ++f)
  {
    long k = 0;
    body >> k;
    if (!body || k < 3)
    {
      error = path + ": bad OFF face " + std::to_string(f);
      return nullptr;
    }
    polys->InsertNextCell(static_cast<int>(k));
    for (long j = 0; j < k; ++j)
    {
      vtkIdType id;
      body >> id;
      if (id < 0 || id >= nv)
      {
        error = path + ": OFF face " + std::to_string(f) + " has a vertex index out of range";
        return nullptr;
      }
      polys->InsertCellPoint(id);
    }
    std::getline(body, line); // optional colour
  }
  if (!body && !body.eof())
  {
    error = path + ": truncated OFF file";
    return nullptr;
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetPolys(polys);
  return out;
}
// Positions ("v") and faces ("f", with optional /texture/normal indices,
// negative = relative) only: vtkOBJReader splits vertices by their normals
// and texture coordinates, which would cut the surface open.
vtkSmartPointer<vtkPolyData> ReadOBJ(const std::string& path, std::string& error)
{
  std::ifstream in(path);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  std::string line;
  long lineNumber = 0;
  std::vector<vtkIdType> face;
  while (std::getline(in, line))
  {
    ++lineNumber;
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v")
    {
      double p[3] = { 0, 0, 0 };
      ls >> p[0] >> p[1] >> p[2];
      points->InsertNextPoint(p);
    }
    else if (tag == "f")
    {
      face.clear();
      std::string token;
      while (ls >> token)
      {
        const long id = std::strtol(token.c_str(), nullptr, 10);
        const long n = static_cast<long>(points->GetNumberOfPoints());
        const long index = id < 0 ? n + id : id - 1;
        if (id == 0 || index < 0 || index >= n)
        {
          error = path + ": face on line " + std::to_string(lineNumber) + " has a vertex index out of range";
          return nullptr;
        }
        face.push_back(index);
      }
      if (face.size() >= 3)
      {
        polys->InsertNextCell(static_cast<vtkIdType>(face.size()), face.data());
      }
    }
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->SetPolys(polys);
  return out;
}
} // namespace

vtkSmartPointer<vtkPolyData> ReadSurfaceMesh(const std::string& path, std::string& error)
{
  std::string ext = path.substr(path.find_last_of('.') + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (!std::ifstream(path))
  {
    error = "cannot open " + path;
    return nullptr;
  }
  vtkSmartPointer<vtkPolyData> out;
  if (ext == "off")
  {
    return ReadOFF(path, error);
  }
  if (ext == "obj")
  {
    return ReadOBJ(path, error);
  }
  if (ext == "vtp")
  {
    vtkNew<vtkXMLPolyDataReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    out = r->GetOutput();
  }
  else if (ext == "vtk")
  {
    vtkNew<vtkPolyDataReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    out = r->GetOutput();
  }
  else
  {
    error = path + ": unknown mesh format (use .off, .obj, .vtp or .vtk)";
    return nullptr;
  }
  if (!out || out->GetNumberOfPoints() == 0)
  {
    error = path + ": no points read";
    return nullptr;
  }
  return out;
}

void SetRoSyOrder(vtkDataObject* output, int n)
{
  vtkNew<vtkIntArray> a;
  a->SetName("RoSyOrder");
  a->InsertNextValue(n);
  output->GetFieldData()->AddArray(a);
}

} // namespace tensorscope
