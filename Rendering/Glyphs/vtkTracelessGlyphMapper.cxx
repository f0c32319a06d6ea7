#include "vtkTracelessGlyphMapper.h"

#include "tsFilterSupport.h"
#include "tsGlyphSettings.h"
#include "tsTensorGlyphs.h"
#include "vtkTracelessSuperquadricGlyphs.h"

#include "vtkActor.h"
#include "vtkCollectionIterator.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLActor.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLIndexBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkShaderProgram.h"
#include "vtkTimerLog.h"
#include "vtk_glew.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <vector>

namespace ts = tensorscope;

namespace
{
// Floats per instance: center (3), frame columns (9), radii (3), exponents
// alpha, beta (2), body color (3), bands: local index of e1 and of e3, linear
// and planar band weights (4).
constexpr int InstanceFloats = 24;

// The vertex shader evaluates tsTensorGlyphs.h's SuperquadricPoint,
// SuperquadricGradient and GlyphBand for the shared unit direction.
const char* VertexShader = R"glsl(
//VTK::System::Dec
in vec3 direction;
in vec3 glyphCenter;
in vec3 glyphFrame0;
in vec3 glyphFrame1;
in vec3 glyphFrame2;
in vec3 glyphRadii;
in vec2 glyphShape;
in vec3 glyphColor;
in vec4 glyphBands;
uniform mat4 MCDCMatrix;
uniform mat3 normalMatrix;
uniform vec3 linearColor;
uniform vec3 planarColor;
uniform float bandWidth;
uniform vec3 baseColor;
out vec3 normalVCVSOutput;
out vec3 vertexColorVSOutput;

// (|a|^p + |b|^p)^(1/p) without overflow (tsTensorGlyphs.h PNorm2).
float pnorm2(float a, float b, float p)
{
  a = abs(a);
  b = abs(b);
  float hi = max(a, b);
  if (hi == 0.0)
  {
    return 0.0;
  }
  float lo = min(a, b);
  return hi * pow(1.0 + pow(lo / hi, p), 1.0 / p);
}

void main()
{
  float alpha = glyphShape.x;
  float beta = glyphShape.y;
  // Radial parametrisation: q = d / F(d)^(beta/2).
  float r = pnorm2(direction.x, direction.y, 2.0 / alpha);
  vec3 q = direction / pnorm2(r, direction.z, 2.0 / beta);
  // Gradient of F at q.
  vec3 a = abs(q);
  float rq = pnorm2(a.x, a.y, 2.0 / alpha);
  vec3 g = vec3(0.0);
  if (rq > 0.0)
  {
    float s = pow(rq, 2.0 / beta - 1.0);
    g.x = s * pow(a.x / rq, 2.0 / alpha - 1.0);
    g.y = s * pow(a.y / rq, 2.0 / alpha - 1.0);
  }
  g.z = pow(a.z, 2.0 / beta - 1.0);
  g *= sign(q);
  mat3 frame = mat3(glyphFrame0, glyphFrame1, glyphFrame2);
  vec3 p = glyphCenter + frame * (q * glyphRadii);
  vec3 n = frame * (g / glyphRadii);
  normalVCVSOutput = normalMatrix * normalize(n);
  vec3 c = glyphColor.x < 0.0 ? baseColor : glyphColor;
  int major = int(glyphBands.x + 0.5);
  int minor = int(glyphBands.y + 0.5);
  if (glyphBands.z > 0.0 && a[major] < bandWidth)
  {
    c = linearColor;
  }
  else if (glyphBands.w > 0.0 && a[minor] < bandWidth)
  {
    c = planarColor;
  }
  vertexColorVSOutput = c;
  gl_Position = MCDCMatrix * vec4(p, 1.0);
}
)glsl";

// VTK's single-headlight model (vtkOpenGLPolyDataMapper, light complexity 1).
const char* FragmentShader = R"glsl(
//VTK::System::Dec
in vec3 normalVCVSOutput;
in vec3 vertexColorVSOutput;
uniform float ambientIntensity;
uniform float diffuseIntensity;
uniform vec3 specularColor;
uniform float specularPower;
uniform float opacity;
uniform vec3 lightColor0;
//VTK::Output::Dec
void main()
{
  vec3 n = normalize(normalVCVSOutput);
  if (gl_FrontFacing == false)
  {
    n = -n;
  }
  float df = max(0.0, n.z);
  float sf = pow(df, specularPower);
  vec3 ambient = ambientIntensity * vertexColorVSOutput;
  vec3 diffuse = df * diffuseIntensity * vertexColorVSOutput * lightColor0;
  vec3 specular = sf * specularColor * lightColor0;
  gl_FragData[0] = vec4(ambient + diffuse + specular, opacity);
}
)glsl";

float Quantized(double c)
{
  return static_cast<float>(std::lround(255.0 * std::clamp(c, 0.0, 1.0)) / 255.0);
}
} // namespace

class vtkTracelessGlyphMapper::Internals
{
public:
  std::vector<float> Instances;
  std::vector<float> Directions;
  std::vector<unsigned int> Indices;
  vtkNew<vtkOpenGLBufferObject> InstanceBuffer;
  vtkNew<vtkOpenGLBufferObject> DirectionBuffer;
  vtkNew<vtkOpenGLIndexBufferObject> IndexBuffer;
  vtkNew<vtkOpenGLVertexArrayObject> VAO;
  vtkShaderProgram* Program = nullptr;
  bool NeedsUpload = false;
  bool AttributesBound = false;
  bool Valid = false;
  vtkMTimeType BuiltTime = 0;
  vtkDataSet* BuiltInput = nullptr;
  vtkNew<vtkMatrix4x4> Temp4;
  vtkNew<vtkMatrix3x3> Temp3;
  float LinearColor[3] = { 0, 0, 0 };
  float PlanarColor[3] = { 0, 0, 0 };
  float BandWidth = 0.0f;
  vtkTimeStamp Stamp;
};

vtkStandardNewMacro(vtkTracelessGlyphMapper);

//------------------------------------------------------------------------------
vtkTracelessGlyphMapper::vtkTracelessGlyphMapper()
  : GlyphSettings(vtkTracelessSuperquadricGlyphs::New())
  , Internal(new Internals)
{
  vtkMath::UninitializeBounds(this->GlyphBounds);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::TENSORS);
}

//------------------------------------------------------------------------------
vtkTracelessGlyphMapper::~vtkTracelessGlyphMapper()
{
  this->GlyphSettings->Delete();
  delete this->Internal;
}

//------------------------------------------------------------------------------
void vtkTracelessGlyphMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GlyphSettings:\n";
  this->GlyphSettings->PrintSelf(os, indent.GetNextIndent());
  os << indent << "NumberOfGlyphs: " << this->NumberOfGlyphs << "\n";
  os << indent << "GPUMemorySize: " << this->GPUMemorySize << "\n";
  os << indent << "BuildTime: " << this->BuildTime << "\n";
}

//------------------------------------------------------------------------------
vtkTracelessSuperquadricGlyphs* vtkTracelessGlyphMapper::GetGlyphSettings()
{
  return this->GlyphSettings;
}

//------------------------------------------------------------------------------
void vtkTracelessGlyphMapper::SetInputData(vtkDataSet* input)
{
  this->SetInputDataInternal(0, input);
}

//------------------------------------------------------------------------------
vtkDataSet* vtkTracelessGlyphMapper::GetInput()
{
  return vtkDataSet::SafeDownCast(this->GetInputDataObject(0, 0));
}

//------------------------------------------------------------------------------
int vtkTracelessGlyphMapper::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  return 1;
}

//------------------------------------------------------------------------------
bool vtkTracelessGlyphMapper::BuildInstances(vtkDataSet* input, double bounds[6])
{
  Internals& in = *this->Internal;
  const double start = vtkTimerLog::GetUniversalTime();
  in.Instances.clear();
  in.Instances.shrink_to_fit();
  this->NumberOfGlyphs = 0;
  vtkMath::UninitializeBounds(bounds);

  const int allowed[] = { 9, 6, 0 };
  int association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  std::string name;
  vtkDataArray* tensors = ts::ResolveInputArray(this, 0,
    this->GetInputArrayToProcess(0, input, association), input, allowed, association, name);
  std::string problem = ts::CheckNotEmpty(input);
  if (problem.empty())
  {
    problem = ts::CheckArray(tensors, name, ts::AssociationName(association), allowed);
  }
  if (problem.empty() && association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    problem = "the tensor array " + name + " is cell data; the glyphs need point data";
  }
  if (!problem.empty())
  {
    vtkErrorMacro("Traceless glyph mapper: " << problem << ".");
    return false;
  }

  vtkTracelessSuperquadricGlyphs* settings = this->GlyphSettings;
  std::vector<vtkIdType> ids;
  settings->SampleIds(input->GetNumberOfPoints(), ids);
  const ts::GlyphOptions options = ts::GlyphOptionsOf(settings);
  const ts::GlyphPalette palette = ts::GlyphPaletteOf(settings);
  const bool colored = settings->GetColorGlyphs();
  const int nc = tensors->GetNumberOfComponents();
  const vtkIdType n = static_cast<vtkIdType>(ids.size());
  std::vector<float> all(static_cast<std::size_t>(n) * InstanceFloats);
  std::vector<char> valid(static_cast<std::size_t>(n), 0);
  std::atomic<vtkIdType> nonFinite(0);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    double c[9], x[3];
    vtkIdType bad = 0;
    for (vtkIdType k = begin; k < end; ++k)
    {
      tensors->GetTuple(ids[k], c);
      const ts::Matrix3 t = ts::TensorFromComponents(c, nc);
      if (!t.allFinite())
      {
        ++bad;
        continue;
      }
      const ts::GlyphShape g = ts::ComputeGlyph(t, options);
      if (!g.Valid)
      {
        continue;
      }
      valid[k] = 1;
      input->GetPoint(ids[k], x);
      float* out = all.data() + static_cast<std::size_t>(k) * InstanceFloats;
      for (int j = 0; j < 3; ++j)
      {
        out[j] = static_cast<float>(x[j]);
      }
      for (int col = 0; col < 3; ++col)
      {
        for (int j = 0; j < 3; ++j)
        {
          out[3 + 3 * col + j] = static_cast<float>(g.Frame(j, col));
        }
      }
      for (int j = 0; j < 3; ++j)
      {
        out[12 + j] = static_cast<float>(g.Radii[j]);
      }
      out[15] = static_cast<float>(g.Alpha);
      out[16] = static_cast<float>(g.Beta);
      const ts::Vector3 body = ts::GlyphBodyColor(g, palette);
      for (int j = 0; j < 3; ++j)
      {
        out[17 + j] = colored ? Quantized(body[j]) : -1.0f;
      }
      out[20] = static_cast<float>(g.MajorAxis);
      out[21] = static_cast<float>(g.MinorAxis);
      out[22] = colored ? static_cast<float>(g.LinearBand) : 0.0f;
      out[23] = colored ? static_cast<float>(g.PlanarBand) : 0.0f;
    }
    nonFinite += bad;
  });
  if (nonFinite > 0)
  {
    vtkWarningMacro("Traceless glyph mapper: " << nonFinite.load() << " of " << n
                                               << " sampled tensors of " << name
                                               << " are NaN or Inf; they get no glyph.");
  }
  // Compact the drawn glyphs, in input order; bounds of the glyph boxes.
  vtkIdType count = 0;
  double lo[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  double hi[3] = { VTK_DOUBLE_MIN, VTK_DOUBLE_MIN, VTK_DOUBLE_MIN };
  for (vtkIdType k = 0; k < n; ++k)
  {
    if (!valid[k])
    {
      continue;
    }
    const float* src = all.data() + static_cast<std::size_t>(k) * InstanceFloats;
    const double reach = std::max({ src[12], src[13], src[14] });
    for (int j = 0; j < 3; ++j)
    {
      lo[j] = std::min(lo[j], double(src[j]) - reach);
      hi[j] = std::max(hi[j], double(src[j]) + reach);
    }
    if (count != k)
    {
      std::copy_n(src, InstanceFloats, all.data() + static_cast<std::size_t>(count) * InstanceFloats);
    }
    ++count;
  }
  all.resize(static_cast<std::size_t>(count) * InstanceFloats);
  all.shrink_to_fit();
  in.Instances.swap(all);
  this->NumberOfGlyphs = count;
  if (count > 0)
  {
    for (int j = 0; j < 3; ++j)
    {
      bounds[2 * j] = lo[j];
      bounds[2 * j + 1] = hi[j];
    }
  }

  // The shared mesh.
  const ts::GlyphGrid grid =
    ts::MakeGlyphGrid(settings->GetThetaResolution(), settings->GetPhiResolution());
  in.Directions.clear();
  for (const ts::Vector3& d : grid.Directions)
  {
    in.Directions.insert(in.Directions.end(), { float(d[0]), float(d[1]), float(d[2]) });
  }
  in.Indices.clear();
  for (const auto& t : grid.Triangles)
  {
    in.Indices.insert(in.Indices.end(),
      { static_cast<unsigned int>(t[0]), static_cast<unsigned int>(t[1]),
        static_cast<unsigned int>(t[2]) });
  }
  for (int j = 0; j < 3; ++j)
  {
    in.LinearColor[j] = Quantized(palette.Linear[j]);
    in.PlanarColor[j] = Quantized(palette.Planar[j]);
  }
  in.BandWidth = colored ? static_cast<float>(options.BandWidth) : 0.0f;
  in.NeedsUpload = true;
  this->BuildTime = vtkTimerLog::GetUniversalTime() - start;
  return true;
}

namespace
{
/// Brings the input up to date and returns it.
vtkDataSet* UpdatedInput(vtkTracelessGlyphMapper* self)
{
  if (self->GetNumberOfInputConnections(0) < 1)
  {
    return nullptr;
  }
  if (!self->GetStatic())
  {
    self->GetInputAlgorithm()->Update();
  }
  return vtkDataSet::SafeDownCast(self->GetInputDataObject(0, 0));
}
} // namespace

//------------------------------------------------------------------------------
double* vtkTracelessGlyphMapper::GetBounds()
{
  Internals& in = *this->Internal;
  vtkDataSet* input = UpdatedInput(this);
  if (!input)
  {
    vtkMath::UninitializeBounds(this->Bounds);
    return this->Bounds;
  }
  const vtkMTimeType t = std::max(
    { input->GetMTime(), this->GlyphSettings->GetMTime(), this->GetMTime() });
  if (input != in.BuiltInput || t > in.BuiltTime)
  {
    in.Valid = this->BuildInstances(input, this->GlyphBounds);
    in.BuiltInput = input;
    in.Stamp.Modified();
    in.BuiltTime = in.Stamp.GetMTime();
  }
  std::copy_n(this->GlyphBounds, 6, this->Bounds);
  return this->Bounds;
}

//------------------------------------------------------------------------------
void vtkTracelessGlyphMapper::Render(vtkRenderer* ren, vtkActor* actor)
{
  Internals& in = *this->Internal;
  this->GetBounds(); // updates the input and rebuilds the instances when needed
  if (!in.Valid || this->NumberOfGlyphs == 0)
  {
    return;
  }
  vtkOpenGLRenderWindow* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!window)
  {
    vtkErrorMacro("vtkTracelessGlyphMapper needs an OpenGL render window.");
    return;
  }
  vtkShaderProgram* program =
    window->GetShaderCache()->ReadyShaderProgram(VertexShader, FragmentShader, "");
  if (!program)
  {
    vtkErrorMacro("Could not compile the glyph shaders.");
    return;
  }
  if (in.NeedsUpload)
  {
    in.InstanceBuffer->Upload(in.Instances, vtkOpenGLBufferObject::ArrayBuffer);
    in.DirectionBuffer->Upload(in.Directions, vtkOpenGLBufferObject::ArrayBuffer);
    in.IndexBuffer->Upload(in.Indices, vtkOpenGLBufferObject::ElementArrayBuffer);
    in.IndexBuffer->IndexCount = in.Indices.size();
    this->GPUMemorySize = static_cast<vtkIdType>(in.Instances.size() * sizeof(float) +
      in.Directions.size() * sizeof(float) + in.Indices.size() * sizeof(unsigned int));
    // The GPU holds them now: keep no CPU copy.
    in.Instances.clear();
    in.Instances.shrink_to_fit();
    in.NeedsUpload = false;
    in.AttributesBound = false;
  }
  if (program != in.Program)
  {
    in.Program = program;
    in.AttributesBound = false;
  }
  in.VAO->Bind();
  if (!in.AttributesBound)
  {
    in.VAO->ShaderProgramChanged();
    in.VAO->Bind();
    in.VAO->AddAttributeArrayWithDivisor(
      program, in.DirectionBuffer, "direction", 0, 3 * sizeof(float), VTK_FLOAT, 3, false, 0, false);
    struct Attribute
    {
      const char* Name;
      int Offset;
      int Size;
    };
    const Attribute attributes[] = { { "glyphCenter", 0, 3 }, { "glyphFrame0", 3, 3 },
      { "glyphFrame1", 6, 3 }, { "glyphFrame2", 9, 3 }, { "glyphRadii", 12, 3 },
      { "glyphShape", 15, 2 }, { "glyphColor", 17, 3 }, { "glyphBands", 20, 4 } };
    for (const Attribute& a : attributes)
    {
      if (!in.VAO->AddAttributeArrayWithDivisor(program, in.InstanceBuffer, a.Name,
            a.Offset * int(sizeof(float)), InstanceFloats * sizeof(float), VTK_FLOAT, a.Size,
            false, 1, false))
      {
        vtkErrorMacro("Could not bind the glyph attribute " << a.Name << ".");
      }
    }
    in.AttributesBound = true;
  }

  // Camera and actor matrices (as vtkOpenGLPolyDataMapper sets them).
  vtkOpenGLCamera* camera = vtkOpenGLCamera::SafeDownCast(ren->GetActiveCamera());
  vtkMatrix4x4 *wcdc, *wcvc, *vcdc;
  vtkMatrix3x3* norms;
  camera->GetKeyMatrices(ren, wcvc, norms, vcdc, wcdc);
  if (!actor->GetIsIdentity())
  {
    vtkMatrix4x4* mcwc;
    vtkMatrix3x3* anorms;
    static_cast<vtkOpenGLActor*>(actor)->GetKeyMatrices(mcwc, anorms);
    vtkMatrix4x4::Multiply4x4(mcwc, wcdc, in.Temp4);
    program->SetUniformMatrix("MCDCMatrix", in.Temp4);
    vtkMatrix3x3::Multiply3x3(anorms, norms, in.Temp3);
    program->SetUniformMatrix("normalMatrix", in.Temp3);
  }
  else
  {
    program->SetUniformMatrix("MCDCMatrix", wcdc);
    program->SetUniformMatrix("normalMatrix", norms);
  }

  // Colors and lighting (headlight: the first light that is switched on).
  vtkProperty* property = actor->GetProperty();
  program->SetUniform3f("linearColor", in.LinearColor);
  program->SetUniform3f("planarColor", in.PlanarColor);
  program->SetUniformf("bandWidth", in.BandWidth);
  program->SetUniformf("ambientIntensity", float(property->GetAmbient()));
  program->SetUniformf("diffuseIntensity", float(property->GetDiffuse()));
  double specular[3];
  property->GetSpecularColor(specular);
  for (double& s : specular)
  {
    s *= property->GetSpecular();
  }
  program->SetUniform3f("specularColor", specular);
  program->SetUniformf("specularPower", float(property->GetSpecularPower()));
  program->SetUniformf("opacity", float(property->GetOpacity()));
  double light[3] = { 1.0, 1.0, 1.0 };
  vtkLightCollection* lights = ren->GetLights();
  lights->InitTraversal();
  while (vtkLight* l = lights->GetNextItem())
  {
    if (l->GetSwitch())
    {
      l->GetDiffuseColor(light);
      for (double& c : light)
      {
        c *= l->GetIntensity();
      }
      break;
    }
  }
  program->SetUniform3f("lightColor0", light);
  // Uncolored glyphs (ColorGlyphs off) take the actor's diffuse color.
  program->SetUniform3f("baseColor", property->GetDiffuseColor());

  in.IndexBuffer->Bind();
  glDrawElementsInstanced(GL_TRIANGLES, static_cast<GLsizei>(in.IndexBuffer->IndexCount),
    GL_UNSIGNED_INT, nullptr, static_cast<GLsizei>(this->NumberOfGlyphs));
  in.IndexBuffer->Release();
  in.VAO->Release();
}

//------------------------------------------------------------------------------
void vtkTracelessGlyphMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  Internals& in = *this->Internal;
  in.InstanceBuffer->ReleaseGraphicsResources();
  in.DirectionBuffer->ReleaseGraphicsResources();
  in.IndexBuffer->ReleaseGraphicsResources();
  in.VAO->ReleaseGraphicsResources();
  in.Program = nullptr;
  in.AttributesBound = false;
  in.BuiltTime = 0; // rebuild (the CPU copy was dropped after the upload)
  this->Superclass::ReleaseGraphicsResources(window);
}
