#include "vtkNRoSySurfaceLICMapper.h"

#include "tsNRoSyInput.h"
#include "tsNRoSyLIC.h"

#include "vtkActor.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkLineIntegralConvolution2D.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLActor.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkWeakPointer.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkNRoSySurfaceLICMapper);

namespace
{
// Shared GLSL helpers of the geometry pass (vertex and fragment shaders).
const char* RoSyGLSLHelpers = R"(
const float rosyPi = 3.14159265358979;
vec2 rosyUnit(vec2 v)
{
  float l = length(v);
  return l > 1e-12 ? v / l : vec2(0.0);
}
)";

// Vertex shader: member choice per vertex by screen angle (4.1.3).
const char* RoSyVSDec = R"(
in vec3 rosyTangentMC;
in vec3 rosyNormalMC;
uniform mat3 rosyNormalMatrix;
uniform int rosyN;
uniform int rosyK;
uniform int rosyNaive;
out vec4 rosyVectorsVSOutput;
out float rosyWeightVSOutput;
// Angle in (-pi, pi] (the tie rule of 4.1.1.1: ties go to the positive side).
float rosyWrap(float a)
{
  return a - 2.0 * rosyPi * ceil((a - rosyPi) / (2.0 * rosyPi));
}
vec3 rosyMember(vec3 t, vec3 b, int j)
{
  float a = 2.0 * rosyPi * float(j) / float(rosyN);
  return cos(a) * t + sin(a) * b;
}
// Index of the member whose screen angle is closest to phi.
int rosyClosest(vec3 t, vec3 b, float phi, out float angle)
{
  int best = 0;
  float bestD = 1e9;
  angle = 0.0;
  for (int j = 0; j < rosyN; ++j)
  {
    vec3 m = rosyMember(t, b, j);
    if (dot(m.xy, m.xy) < 1e-24)
    {
      continue;
    }
    float a = rosyWrap(atan(m.y, m.x) - phi);
    if (abs(a) < bestD)
    {
      bestD = abs(a);
      best = j;
      angle = a;
    }
  }
  return best;
}
)";

const char* RoSyVSImpl = R"(
  {
    vec3 t = rosyNormalMatrix * rosyTangentMC;
    vec3 nrm = rosyNormalMatrix * rosyNormalMC;
    rosyVectorsVSOutput = vec4(0.0);
    rosyWeightVSOutput = 0.5;
    float tl = length(t), nl = length(nrm);
    if (tl > 1e-20 && nl > 1e-20)
    {
      t /= tl;
      nrm /= nl;
      // Members are rotations of t in the tangent plane (about the normal).
      vec3 b = cross(nrm, t);
      float a0, a1;
      int j0 = rosyClosest(t, b, 0.0, a0);
      if (rosyNaive == 1)
      {
        // V_0 and its quarter turn: the fragment shader rebuilds all N.
        vec3 t0 = rosyMember(t, b, j0);
        rosyVectorsVSOutput = vec4(t0.xy, cross(nrm, t0).xy);
      }
      else
      {
        int j1 = rosyClosest(t, b, rosyPi / float(rosyN), a1);
        // V_k, V'_k: k steps of 2 pi / N further in the tangent plane.
        rosyVectorsVSOutput = vec4(rosyUnit(rosyMember(t, b, j0 + rosyK).xy),
                                   rosyUnit(rosyMember(t, b, j1 + rosyK).xy));
        // Weight of I: cos^2(N a0 / 2), a0 the screen angle of V_0 (4.1.1.3,
        // half-angle form as in tsNRoSyLIC.h).
        rosyWeightVSOutput = 0.5 * (1.0 + cos(float(rosyN) * a0));
      }
    }
  }
)";

const char* RoSyFSDec = R"(
uniform int rosyNaive;
in vec4 rosyVectorsVSOutput;
in float rosyWeightVSOutput;
)";

const char* RoSyFSImpl = R"(
  {
    vec4 rosyV = rosyVectorsVSOutput;
    if (rosyNaive == 0)
    {
      rosyV = vec4(rosyUnit(rosyV.xy), rosyUnit(rosyV.zw));
    }
    gl_FragData[1] = rosyV;
    gl_FragData[2] = vec4(rosyWeightVSOutput, 1.0, gl_FragCoord.z, 1.0);
  }
)";

// Accumulation of the two LIC images of a member pair (additive blending).
const char* AccumulateFS = R"(
uniform sampler2D texA;
uniform sampler2D texB;
)";
const char* AccumulateFSImpl = R"(
  gl_FragData[0] = vec4(texture(texA, texCoord).r, texture(texB, texCoord).r, 0.0, 0.0);
)";

// The naive N-RoSy LIC (4.2) in one fragment pass.
const char* NaiveFS = R"(
uniform sampler2D texFrame;
uniform sampler2D texNoise;
uniform vec2 uTexSize;
uniform vec2 uNoiseBoundsPt1;
uniform int uN;
uniform int uM;
uniform int uSteps;
uniform float uStep;
const float rosyPi = 3.14159265358979;
float rosyNoise(vec2 p)
{
  return texture(texNoise, (p / uTexSize) / uNoiseBoundsPt1).r;
}
// The screen member closest to prev of the N-RoSy at pixel position p.
bool rosyClosest(vec2 p, vec2 prev, out vec2 dir)
{
  vec4 f = texture(texFrame, p / uTexSize);
  float best = -2.0;
  bool found = false;
  dir = vec2(0.0);
  for (int j = 0; j < uN; ++j)
  {
    float a = 2.0 * rosyPi * float(j) / float(uN);
    vec2 m = cos(a) * f.xy + sin(a) * f.zw;
    float l = length(m);
    if (l < 1e-12)
    {
      continue;
    }
    m /= l;
    float d = dot(m, prev);
    if (d > best)
    {
      best = d;
      dir = m;
      found = true;
    }
  }
  return found;
}
bool rosyInside(vec2 p)
{
  return p.x >= 0.0 && p.y >= 0.0 && p.x <= uTexSize.x && p.y <= uTexSize.y;
}
)";
const char* NaiveFSImpl = R"(
  vec2 p0 = texCoord * uTexSize;
  vec4 f0 = texture(texFrame, texCoord);
  float centre = rosyNoise(p0);
  float total = 0.0;
  for (int k = 0; k < uM; ++k)
  {
    float a = 2.0 * rosyPi * float(k) / float(uN);
    vec2 start = cos(a) * f0.xy + sin(a) * f0.zw;
    float sum = centre;
    float count = 1.0;
    if (length(start) > 1e-12)
    {
      start = normalize(start);
      for (int side = 0; side < 2; ++side)
      {
        float h = side == 0 ? -uStep : uStep;
        vec2 p = p0;
        vec2 d = start;
        for (int s = 0; s < uSteps; ++s)
        {
          vec2 da, db;
          if (!rosyClosest(p, d, da))
          {
            break;
          }
          vec2 mid = p + 0.5 * h * da;
          if (!rosyInside(mid) || !rosyClosest(mid, da, db))
          {
            break;
          }
          p += h * db;
          d = db;
          if (!rosyInside(p))
          {
            break;
          }
          sum += rosyNoise(p);
          count += 1.0;
        }
      }
    }
    total += sum / count;
  }
  gl_FragData[0] = vec4(total / float(uM), 0.0, 0.0, 0.0);
)";

// Blending of I and I' (4.1.1.3) and the surface mask, for the mean.
const char* BlendFS = R"(
uniform sampler2D texAccum;
uniform sampler2D texAux;
uniform int uNaive;
uniform float uM;
)";
const char* BlendFSImpl = R"(
  vec4 acc = texture(texAccum, texCoord);
  vec4 aux = texture(texAux, texCoord);
  if (aux.g < 0.5)
  {
    gl_FragData[0] = vec4(0.0);
  }
  else
  {
    float w = aux.r;
    float P = uNaive == 1 ? acc.r : (w * acc.r + (1.0 - w) * acc.g) / uM;
    gl_FragData[0] = vec4(P, 1.0, 0.0, 0.0);
  }
)";

// Contrast correction (eq. 4.3), lighting, depth: into the renderer's frame.
const char* CompositeFS = R"(
uniform sampler2D texReduce;
uniform sampler2D texAux;
uniform sampler2D texLit;
uniform float uMu;
uniform int uCorrect;
uniform int uLighting;
uniform float uGain;
)";
const char* CompositeFSImpl = R"(
  vec4 r = textureLod(texReduce, texCoord, 0.0);
  if (r.g < 0.5)
  {
    discard;
  }
  float mu = uMu;
  float P = r.r;
  if (uCorrect == 1)
  {
    P = clamp(uGain * (P - mu) + mu, 0.0, 1.0);
  }
  vec3 rgb = uLighting == 1 ? P * texture(texLit, texCoord).rgb : vec3(P);
  gl_FragData[0] = vec4(rgb, 1.0);
  gl_FragDepth = texture(texAux, texCoord).b;
)";

std::unique_ptr<vtkOpenGLQuadHelper> MakeQuad(vtkOpenGLRenderWindow* renWin, const char* dec, const char* impl)
{
  std::string fs = vtkOpenGLRenderUtilities::GetFullScreenQuadFragmentShaderTemplate();
  vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Decl", dec);
  vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Impl", impl);
  return std::unique_ptr<vtkOpenGLQuadHelper>(new vtkOpenGLQuadHelper(renWin, nullptr, fs.c_str(), ""));
}

vtkSmartPointer<vtkTextureObject> MakeTexture(vtkOpenGLRenderWindow* renWin, int w, int h, int comps, int type)
{
  auto t = vtkSmartPointer<vtkTextureObject>::New();
  t->SetContext(renWin);
  t->SetWrapS(vtkTextureObject::ClampToEdge);
  t->SetWrapT(vtkTextureObject::ClampToEdge);
  t->SetMinificationFilter(vtkTextureObject::Nearest);
  t->SetMagnificationFilter(vtkTextureObject::Nearest);
  t->Allocate2D(static_cast<unsigned>(w), static_cast<unsigned>(h), comps, type);
  return t;
}
} // namespace

//------------------------------------------------------------------------------
class vtkNRoSySurfaceLICMapper::Internals
{
public:
  // Prepared input.
  vtkSmartPointer<vtkPolyData> Surface;
  vtkSmartPointer<vtkFloatArray> Tangents, Normals;
  const void* InputObject = nullptr;
  vtkMTimeType InputTime = 0;
  const void* ArrayObject = nullptr;
  vtkMTimeType ArrayTime = 0;
  int OrderSetting = -1;
  bool Prepared = false;
  bool Ok = false;
  int N = 0;

  // Per-render state read by the shaders.
  int Pass = 0;
  bool NaivePass = false;

  // GPU resources.
  vtkWeakPointer<vtkOpenGLRenderWindow> Context;
  int Width = 0, Height = 0;
  int NoiseSize = -1, NoiseSeed = 0, NoiseWidth = 0, NoiseHeight = 0;
  vtkSmartPointer<vtkOpenGLFramebufferObject> GeometryFBO, PassFBO;
  vtkSmartPointer<vtkTextureObject> Lit, Vectors, Aux, Depth, Accum, Reduce, Noise;
  vtkSmartPointer<vtkLineIntegralConvolution2D> LIC;
  std::unique_ptr<vtkOpenGLQuadHelper> AccumulateQuad, NaiveQuad, BlendQuad, CompositeQuad;

  void Release(vtkWindow* win)
  {
    for (auto* q : { &this->AccumulateQuad, &this->NaiveQuad, &this->BlendQuad, &this->CompositeQuad })
    {
      if (*q)
      {
        (*q)->ReleaseGraphicsResources(win);
        q->reset();
      }
    }
    for (auto* t : { &this->Lit, &this->Vectors, &this->Aux, &this->Depth, &this->Accum, &this->Reduce, &this->Noise })
    {
      if (*t)
      {
        (*t)->ReleaseGraphicsResources(win);
        *t = nullptr;
      }
    }
    for (auto* f : { &this->GeometryFBO, &this->PassFBO })
    {
      if (*f)
      {
        (*f)->ReleaseGraphicsResources(win);
        *f = nullptr;
      }
    }
    this->LIC = nullptr;
    this->Context = nullptr;
    this->Width = this->Height = 0;
    this->NoiseSize = -1;
  }

  /// (Re)allocates what depends on the context, the viewport size and the noise.
  void Allocate(vtkOpenGLRenderWindow* renWin, int w, int h, int noiseSize, int seed)
  {
    if (this->Context != renWin)
    {
      if (this->Context)
      {
        this->Release(this->Context);
      }
      this->Context = renWin;
      this->GeometryFBO = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
      this->GeometryFBO->SetContext(renWin);
      this->PassFBO = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
      this->PassFBO->SetContext(renWin);
      this->LIC = vtkSmartPointer<vtkLineIntegralConvolution2D>::New();
      this->LIC->SetContext(renWin);
      this->AccumulateQuad = MakeQuad(renWin, AccumulateFS, AccumulateFSImpl);
      this->NaiveQuad = MakeQuad(renWin, NaiveFS, NaiveFSImpl);
      this->BlendQuad = MakeQuad(renWin, BlendFS, BlendFSImpl);
      this->CompositeQuad = MakeQuad(renWin, CompositeFS, CompositeFSImpl);
    }
    if (this->Width != w || this->Height != h)
    {
      this->Width = w;
      this->Height = h;
      this->Lit = MakeTexture(renWin, w, h, 4, VTK_UNSIGNED_CHAR);
      this->Vectors = MakeTexture(renWin, w, h, 4, VTK_FLOAT);
      this->Aux = MakeTexture(renWin, w, h, 4, VTK_FLOAT);
      this->Accum = MakeTexture(renWin, w, h, 4, VTK_FLOAT);
      this->Reduce = MakeTexture(renWin, w, h, 4, VTK_FLOAT);
      this->Depth = vtkSmartPointer<vtkTextureObject>::New();
      this->Depth->SetContext(renWin);
      this->Depth->AllocateDepth(static_cast<unsigned>(w), static_cast<unsigned>(h), vtkTextureObject::Float32);
      this->NoiseSize = -1; // noise of viewport size follows the viewport
    }
    if (this->NoiseSize != noiseSize || this->NoiseSeed != seed)
    {
      this->NoiseSize = noiseSize;
      this->NoiseSeed = seed;
      this->NoiseWidth = noiseSize > 0 ? noiseSize : w;
      this->NoiseHeight = noiseSize > 0 ? noiseSize : h;
      // One shared binary white-noise texture (as the CPU core's).
      std::vector<float> values =
        tensorscope::MakeWhiteNoise(this->NoiseWidth, this->NoiseHeight, static_cast<unsigned>(seed));
      this->Noise = vtkSmartPointer<vtkTextureObject>::New();
      this->Noise->SetContext(renWin);
      this->Noise->Create2DFromRaw(static_cast<unsigned>(this->NoiseWidth), static_cast<unsigned>(this->NoiseHeight),
        1, VTK_FLOAT, values.data());
      vtkLineIntegralConvolution2D::SetNoiseTexParameters(this->Noise);
    }
  }

  /// Binds the pass framebuffer with @p tex as its only color attachment.
  void BindPassTarget(vtkOpenGLState* ostate, vtkTextureObject* tex)
  {
    this->PassFBO->Bind();
    this->PassFBO->AddColorAttachment(0U, tex);
    this->PassFBO->ActivateDrawBuffers(1);
    ostate->vtkglViewport(0, 0, this->Width, this->Height);
  }
};

//------------------------------------------------------------------------------
vtkNRoSySurfaceLICMapper::vtkNRoSySurfaceLICMapper()
  : Internal(new Internals)
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::VECTORS);
  this->ScalarVisibilityOff();
}

vtkNRoSySurfaceLICMapper::~vtkNRoSySurfaceLICMapper()
{
  delete this->Internal;
}

//------------------------------------------------------------------------------
void vtkNRoSySurfaceLICMapper::ReleaseGraphicsResources(vtkWindow* win)
{
  // (Idempotent: the superclass may call back here through its resource
  // callback.)
  this->Internal->Release(win);
  this->Superclass::ReleaseGraphicsResources(win);
}

//------------------------------------------------------------------------------
bool vtkNRoSySurfaceLICMapper::PrepareInput(vtkPolyData* input)
{
  Internals& in = *this->Internal;
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* array = input ? this->GetInputArrayToProcess(0, input, association) : nullptr;
  if (in.Prepared && in.InputObject == input && input && in.InputTime == input->GetMTime() &&
    in.ArrayObject == array && (!array || in.ArrayTime == array->GetMTime()) && in.OrderSetting == this->Order)
  {
    return in.Ok;
  }
  in.Prepared = true;
  in.Ok = false;
  in.InputObject = input;
  in.InputTime = input ? input->GetMTime() : 0;
  in.ArrayObject = array;
  in.ArrayTime = array ? array->GetMTime() : 0;
  in.OrderSetting = this->Order;
  in.Surface = nullptr;

  auto fail = [this](const std::string& message) {
    vtkErrorMacro(<< message << "; nothing is rendered");
    return false;
  };
  if (!input || !input->GetPoints() || input->GetNumberOfPoints() == 0 || input->GetNumberOfPolys() == 0)
  {
    return fail("the input has no triangles");
  }
  vtkIdType nonTriangles = input->GetNumberOfVerts() + input->GetNumberOfLines() + input->GetNumberOfStrips();
  {
    vtkCellArray* polys = input->GetPolys();
    for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
    {
      if (polys->GetCellSize(c) != 3)
      {
        ++nonTriangles;
      }
    }
  }
  if (nonTriangles > 0)
  {
    return fail("the input has " + std::to_string(nonTriangles) +
      " cells that are not triangles (vertices, lines, strips or polygons): triangulate it (vtkTriangleFilter)");
  }
  if (!array)
  {
    return fail("the input has no member-vector array (input array 0; SetInputArrayToProcess)");
  }
  const std::string name = array->GetName() ? array->GetName() : "(unnamed)";
  if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    return fail("the member-vector array '" + name + "' must be a point array (the field is vertex-based)");
  }
  if (array->GetNumberOfComponents() != 3)
  {
    return fail("the member-vector array '" + name + "' has " + std::to_string(array->GetNumberOfComponents()) +
      " components; 3 (a tangent member vector) expected");
  }
  int n = 0;
  const std::string orderError = tensorscope::ResolveOrder(this->Order, input, n);
  if (!orderError.empty())
  {
    return fail(orderError);
  }

  // Point normals: the input's, or vtkPolyDataNormals' (no splitting: the
  // points stay those of the field).
  vtkDataArray* normals = input->GetPointData()->GetNormals();
  vtkSmartPointer<vtkPolyData> withNormals;
  if (!normals || normals->GetNumberOfComponents() != 3)
  {
    vtkNew<vtkPolyData> bare;
    bare->SetPoints(input->GetPoints());
    bare->SetPolys(input->GetPolys());
    vtkNew<vtkPolyDataNormals> normalsFilter;
    normalsFilter->SetInputData(bare);
    normalsFilter->SplittingOff();
    normalsFilter->ConsistencyOff();
    normalsFilter->ComputePointNormalsOn();
    normalsFilter->ComputeCellNormalsOff();
    normalsFilter->Update();
    withNormals = normalsFilter->GetOutput();
    normals = withNormals->GetPointData()->GetNormals();
  }
  const vtkIdType np = input->GetNumberOfPoints();
  auto tangents = vtkSmartPointer<vtkFloatArray>::New();
  tangents->SetName("NRoSyTangent");
  tangents->SetNumberOfComponents(3);
  tangents->SetNumberOfTuples(np);
  auto unitNormals = vtkSmartPointer<vtkFloatArray>::New();
  unitNormals->SetName("Normals");
  unitNormals->SetNumberOfComponents(3);
  unitNormals->SetNumberOfTuples(np);
  vtkIdType nonFinite = 0, nonZero = 0;
  for (vtkIdType i = 0; i < np; ++i)
  {
    double m[3], nn[3];
    array->GetTuple(i, m);
    normals->GetTuple(i, nn);
    if (!std::isfinite(m[0]) || !std::isfinite(m[1]) || !std::isfinite(m[2]))
    {
      ++nonFinite;
      continue;
    }
    const double nl = std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
    for (double& c : nn)
    {
      c = nl > 0.0 ? c / nl : 0.0;
    }
    // The tangent part of the member, normalized (the strength is not used).
    // Members and normals are usually single precision, and the normals may
    // come from another computation than the one that built the members: a
    // tangent part below 1e-5 of the member is rounding, not a direction.
    const double d = m[0] * nn[0] + m[1] * nn[1] + m[2] * nn[2];
    double t[3] = { m[0] - d * nn[0], m[1] - d * nn[1], m[2] - d * nn[2] };
    const double ml = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
    const double tl = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    if (ml > 0.0 && tl > 1e-5 * ml)
    {
      ++nonZero;
      for (double& c : t)
      {
        c /= tl;
      }
    }
    else
    {
      t[0] = t[1] = t[2] = 0.0;
    }
    tangents->SetTuple(i, t);
    unitNormals->SetTuple(i, nn);
  }
  if (nonFinite > 0)
  {
    return fail("the member-vector array '" + name + "' has " + std::to_string(nonFinite) + " non-finite (NaN/Inf) vectors");
  }
  if (nonZero == 0)
  {
    return fail("the field '" + name +
      "' is zero (or normal to the surface) everywhere: there is no direction to convolve along");
  }
  in.Surface = vtkSmartPointer<vtkPolyData>::New();
  in.Surface->SetPoints(input->GetPoints());
  in.Surface->SetPolys(input->GetPolys());
  in.Surface->GetPointData()->SetNormals(unitNormals);
  in.Surface->GetPointData()->AddArray(tangents);
  in.Tangents = tangents;
  in.Normals = unitNormals;
  in.N = n;
  in.Ok = true;
  return true;
}

//------------------------------------------------------------------------------
void vtkNRoSySurfaceLICMapper::BuildBufferObjects(vtkRenderer* ren, vtkActor* act)
{
  if (this->Internal->Ok)
  {
    this->VBOs->CacheDataArray("rosyTangentMC", this->Internal->Tangents, ren, VTK_FLOAT);
    this->VBOs->CacheDataArray("rosyNormalMC", this->Internal->Normals, ren, VTK_FLOAT);
  }
  this->Superclass::BuildBufferObjects(ren, act);
}

//------------------------------------------------------------------------------
void vtkNRoSySurfaceLICMapper::ReplaceShaderValues(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  std::string vs = shaders[vtkShader::Vertex]->GetSource();
  std::string fs = shaders[vtkShader::Fragment]->GetSource();
  vtkShaderProgram::Substitute(vs, "//VTK::TCoord::Dec",
    std::string(RoSyGLSLHelpers) + RoSyVSDec + "//VTK::TCoord::Dec");
  vtkShaderProgram::Substitute(vs, "//VTK::TCoord::Impl", std::string(RoSyVSImpl) + "//VTK::TCoord::Impl");
  vtkShaderProgram::Substitute(fs, "//VTK::TCoord::Dec",
    std::string(RoSyGLSLHelpers) + RoSyFSDec + "//VTK::TCoord::Dec");
  vtkShaderProgram::Substitute(fs, "//VTK::TCoord::Impl", std::string(RoSyFSImpl) + "//VTK::TCoord::Impl", false);
  shaders[vtkShader::Vertex]->SetSource(vs);
  shaders[vtkShader::Fragment]->SetSource(fs);
  this->Superclass::ReplaceShaderValues(shaders, ren, act);
}

//------------------------------------------------------------------------------
void vtkNRoSySurfaceLICMapper::SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  this->Superclass::SetMapperShaderParameters(cellBO, ren, act);
  vtkShaderProgram* program = cellBO.Program;
  program->SetUniformi("rosyN", this->Internal->N);
  program->SetUniformi("rosyK", this->Internal->Pass);
  program->SetUniformi("rosyNaive", this->Internal->NaivePass ? 1 : 0);
  // Model to view for directions (as VTK's normalMatrix).
  vtkMatrix4x4 *wcvc, *vcdc, *wcdc;
  vtkMatrix3x3* norms;
  static_cast<vtkOpenGLCamera*>(ren->GetActiveCamera())->GetKeyMatrices(ren, wcvc, norms, vcdc, wcdc);
  if (act->GetIsIdentity())
  {
    program->SetUniformMatrix("rosyNormalMatrix", norms);
  }
  else
  {
    vtkMatrix4x4* mcwc;
    vtkMatrix3x3* anorms;
    static_cast<vtkOpenGLActor*>(act)->GetKeyMatrices(mcwc, anorms);
    vtkNew<vtkMatrix3x3> m;
    vtkMatrix3x3::Multiply3x3(anorms, norms, m);
    program->SetUniformMatrix("rosyNormalMatrix", m);
  }
}

//------------------------------------------------------------------------------
void vtkNRoSySurfaceLICMapper::RenderPiece(vtkRenderer* ren, vtkActor* act)
{
  this->LastRenderPainted = false;
  if (ren->GetRenderWindow()->CheckAbortStatus())
  {
    return;
  }
  vtkOpenGLRenderWindow* renWin = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!renWin)
  {
    vtkErrorMacro("an OpenGL render window is required");
    return;
  }
  vtkPolyData* input = this->GetInput();
  if (input && !this->Static && this->GetInputAlgorithm())
  {
    this->InvokeEvent(vtkCommand::StartEvent, nullptr);
    this->GetInputAlgorithm()->Update();
    this->InvokeEvent(vtkCommand::EndEvent, nullptr);
    input = this->GetInput();
  }
  if (!this->PrepareInput(input))
  {
    return;
  }
  Internals& in = *this->Internal;
  const int n = in.N;
  const int m = tensorscope::MemberFieldCount(n);
  this->NumberOfMemberFields = m;
  this->NumberOfLICPasses = this->NaiveLIC ? 1 : 2 * m;

  int w = 0, h = 0, x0 = 0, y0 = 0;
  ren->GetTiledSizeAndOrigin(&w, &h, &x0, &y0);
  if (w < 2 || h < 2)
  {
    return;
  }
  vtkOpenGLClearErrorMacro();
  in.Allocate(renWin, w, h, this->NoiseTextureSize, this->NoiseSeed);
  vtkOpenGLState* ostate = renWin->GetState();
  vtkOpenGLShaderCache* cache = renWin->GetShaderCache();

  // Saved state, restored at the end of the scope.
  vtkOpenGLState::ScopedglViewport savedViewport(ostate);
  vtkOpenGLState::ScopedglScissor savedScissor(ostate);
  vtkOpenGLState::ScopedglEnableDisable savedBlend(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable savedDepthTest(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedScissorTest(ostate, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedCull(ostate, GL_CULL_FACE);
  vtkOpenGLState::ScopedglBlendFuncSeparate savedBlendFunc(ostate);
  vtkOpenGLState::ScopedglClearColor savedClearColor(ostate);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(ostate);
  vtkOpenGLState::ScopedglColorMask savedColorMask(ostate);
  vtkOpenGLState::ScopedglDepthFunc savedDepthFunc(ostate);
  ostate->PushFramebufferBindings();

  // The surface we draw is the prepared one (normals, unit tangents).
  this->CurrentInput = in.Surface;
  in.NaivePass = this->NaiveLIC;
  const int licSteps = std::max(0, static_cast<int>(std::floor(0.5 * this->KernelLength / this->StepSize)));
  vtkLineIntegralConvolution2D* lic = in.LIC;
  lic->SetEnhancedLIC(0);
  lic->SetEnhanceContrast(vtkLineIntegralConvolution2D::ENHANCE_CONTRAST_OFF);
  lic->SetAntiAlias(0);
  lic->SetNumberOfSteps(licSteps);
  // Unit screen vectors in pixels, turned into texture units by the LIC
  // (TransformVectors): a step of StepSize pixels.
  lic->SetStepSize(this->StepSize);
  lic->SetNormalizeVectors(0);
  lic->SetTransformVectors(1);
  lic->SetMaskThreshold(0.0);

  const int passes = this->NaiveLIC ? 1 : m;
  bool ok = true;
  for (int k = 0; k < passes && ok; ++k)
  {
    // Geometry: lit color, member vectors of pass k, weight/mask/depth.
    in.Pass = k;
    in.GeometryFBO->Bind();
    in.GeometryFBO->AddColorAttachment(0U, in.Lit);
    in.GeometryFBO->AddColorAttachment(1U, in.Vectors);
    in.GeometryFBO->AddColorAttachment(2U, in.Aux);
    in.GeometryFBO->AddDepthAttachment(in.Depth);
    in.GeometryFBO->ActivateDrawBuffers(3);
    if (!in.GeometryFBO->CheckFrameBufferStatus(GL_FRAMEBUFFER))
    {
      vtkErrorMacro("the off-screen framebuffer of the geometry pass is incomplete");
      ok = false;
      break;
    }
    ostate->vtkglViewport(0, 0, w, h);
    ostate->vtkglDisable(GL_SCISSOR_TEST);
    ostate->vtkglDisable(GL_BLEND);
    ostate->vtkglEnable(GL_DEPTH_TEST);
    ostate->vtkglDepthFunc(GL_LEQUAL);
    ostate->vtkglDepthMask(GL_TRUE);
    ostate->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    ostate->vtkglClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    this->UpdateCameraShiftScale(ren, act);
    this->RenderPieceStart(ren, act);
    this->RenderPieceDraw(ren, act);
    this->RenderPieceFinish(ren, act);
    ostate->vtkglDisable(GL_DEPTH_TEST);
    ostate->vtkglDisable(GL_CULL_FACE);

    if (this->NaiveLIC)
    {
      // One fragment pass: the naive LIC (4.2) into Accum.r.
      in.BindPassTarget(ostate, in.Accum);
      in.Vectors->SetMinificationFilter(vtkTextureObject::Linear);
      in.Vectors->SetMagnificationFilter(vtkTextureObject::Linear);
      in.Vectors->Activate();
      in.Noise->Activate();
      vtkShaderProgram* p = in.NaiveQuad->Program;
      cache->ReadyShaderProgram(p);
      p->SetUniformi("texFrame", in.Vectors->GetTextureUnit());
      p->SetUniformi("texNoise", in.Noise->GetTextureUnit());
      const float texSize[2] = { float(w), float(h) };
      const float bounds[2] = { (in.NoiseWidth + 1.0f) / w, (in.NoiseHeight + 1.0f) / h };
      p->SetUniform2f("uTexSize", texSize);
      p->SetUniform2f("uNoiseBoundsPt1", bounds);
      p->SetUniformi("uN", n);
      p->SetUniformi("uM", m);
      p->SetUniformi("uSteps", licSteps);
      p->SetUniformf("uStep", static_cast<float>(this->StepSize));
      in.NaiveQuad->Render();
      in.Vectors->Deactivate();
      in.Noise->Deactivate();
      in.PassFBO->RemoveColorAttachment(0U);
      in.Vectors->SetMinificationFilter(vtkTextureObject::Nearest);
      in.Vectors->SetMagnificationFilter(vtkTextureObject::Nearest);
      continue;
    }

    // Our method: LIC of V_k (components 0, 1) and V'_k (2, 3) on the GPU.
    vtkSmartPointer<vtkTextureObject> images[2];
    for (int set = 0; set < 2; ++set)
    {
      lic->SetComponentIds(2 * set, 2 * set + 1);
      images[set].TakeReference(lic->Execute(in.Vectors, in.Noise));
      if (!images[set])
      {
        vtkErrorMacro("the GPU line integral convolution failed");
        ok = false;
      }
    }
    if (!ok)
    {
      break;
    }
    in.Vectors->SetMinificationFilter(vtkTextureObject::Nearest);
    in.Vectors->SetMagnificationFilter(vtkTextureObject::Nearest);
    // Uniform blending: Accum += (I_k, I'_k) (additive blending).
    in.BindPassTarget(ostate, in.Accum);
    if (k == 0)
    {
      ostate->vtkglClearColor(0.0f, 0.0f, 0.0f, 0.0f);
      ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
    }
    ostate->vtkglEnable(GL_BLEND);
    ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
    images[0]->Activate();
    images[1]->Activate();
    vtkShaderProgram* p = in.AccumulateQuad->Program;
    cache->ReadyShaderProgram(p);
    p->SetUniformi("texA", images[0]->GetTextureUnit());
    p->SetUniformi("texB", images[1]->GetTextureUnit());
    in.AccumulateQuad->Render();
    images[0]->Deactivate();
    images[1]->Deactivate();
    ostate->vtkglDisable(GL_BLEND);
    in.PassFBO->RemoveColorAttachment(0U);
  }
  in.GeometryFBO->Bind();
  in.GeometryFBO->RemoveColorAttachment(0U);
  in.GeometryFBO->RemoveColorAttachment(1U);
  in.GeometryFBO->RemoveColorAttachment(2U);
  in.GeometryFBO->RemoveDepthAttachment();
  in.GeometryFBO->DeactivateDrawBuffers();

  if (ok)
  {
    // Blend I and I' (4.1.1.3) into Reduce = (P, mask); mu from a read-back.
    in.BindPassTarget(ostate, in.Reduce);
    ostate->vtkglDisable(GL_BLEND);
    in.Accum->Activate();
    in.Aux->Activate();
    vtkShaderProgram* p = in.BlendQuad->Program;
    cache->ReadyShaderProgram(p);
    p->SetUniformi("texAccum", in.Accum->GetTextureUnit());
    p->SetUniformi("texAux", in.Aux->GetTextureUnit());
    p->SetUniformi("uNaive", this->NaiveLIC ? 1 : 0);
    p->SetUniformf("uM", static_cast<float>(m));
    in.BlendQuad->Render();
    in.Accum->Deactivate();
    in.Aux->Deactivate();
    // mu: the mean of P over the surface, from a read-back of (P, mask).
    in.PassFBO->ActivateReadBuffer(0U);
    std::vector<float> pm(2 * static_cast<size_t>(w) * h);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RG, GL_FLOAT, pm.data());
    double sum = 0.0, count = 0.0;
    for (size_t i = 0; i < pm.size(); i += 2)
    {
      sum += pm[i];
      count += pm[i + 1];
    }
    this->LastMean = count > 0.0 ? sum / count : 0.5;
    this->LastSurfacePixels = static_cast<vtkIdType>(count + 0.5);
    in.PassFBO->RemoveColorAttachment(0U);
  }
  ostate->PopFramebufferBindings();

  if (ok)
  {
    // Contrast correction, lighting and depth, into the renderer's frame.
    ostate->vtkglViewport(x0, y0, w, h);
    ostate->vtkglScissor(x0, y0, w, h);
    ostate->vtkglEnable(GL_SCISSOR_TEST);
    ostate->vtkglEnable(GL_DEPTH_TEST);
    ostate->vtkglDepthFunc(GL_LEQUAL);
    ostate->vtkglDepthMask(GL_TRUE);
    ostate->vtkglDisable(GL_BLEND);
    in.Reduce->Activate();
    in.Aux->Activate();
    in.Lit->Activate();
    vtkShaderProgram* p = in.CompositeQuad->Program;
    cache->ReadyShaderProgram(p);
    p->SetUniformi("texReduce", in.Reduce->GetTextureUnit());
    p->SetUniformi("texAux", in.Aux->GetTextureUnit());
    p->SetUniformi("texLit", in.Lit->GetTextureUnit());
    p->SetUniformf("uMu", static_cast<float>(this->LastMean));
    p->SetUniformi("uCorrect", this->ContrastCorrection ? 1 : 0);
    p->SetUniformi("uLighting", this->Lighting ? 1 : 0);
    p->SetUniformf("uGain", static_cast<float>(this->ContrastEnhancement * std::sqrt(double(m))));
    in.CompositeQuad->Render();
    in.Reduce->Deactivate();
    in.Aux->Deactivate();
    in.Lit->Deactivate();
    this->LastRenderPainted = true;
  }
  vtkOpenGLCheckErrorMacro("failed during the N-RoSy surface LIC");
}

//------------------------------------------------------------------------------
void vtkNRoSySurfaceLICMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Order: " << this->Order << "\n";
  os << indent << "KernelLength: " << this->KernelLength << "\n";
  os << indent << "StepSize: " << this->StepSize << "\n";
  os << indent << "NoiseTextureSize: " << this->NoiseTextureSize << "\n";
  os << indent << "NoiseSeed: " << this->NoiseSeed << "\n";
  os << indent << "ContrastCorrection: " << (this->ContrastCorrection ? "On" : "Off") << "\n";
  os << indent << "ContrastEnhancement: " << this->ContrastEnhancement << "\n";
  os << indent << "Lighting: " << (this->Lighting ? "On" : "Off") << "\n";
  os << indent << "NaiveLIC: " << (this->NaiveLIC ? "On" : "Off") << "\n";
  os << indent << "NumberOfMemberFields: " << this->NumberOfMemberFields << "\n";
  os << indent << "NumberOfLICPasses: " << this->NumberOfLICPasses << "\n";
  os << indent << "LastRenderPainted: " << this->LastRenderPainted << "\n";
  os << indent << "LastMean: " << this->LastMean << "\n";
  os << indent << "LastSurfacePixels: " << this->LastSurfacePixels << "\n";
}
