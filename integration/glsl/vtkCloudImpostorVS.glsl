//VTK::System::Dec
// Cloud impostors (DESIGN.md §2, SkyWorks): a quad through the cloud's centre, facing the eye it
// was captured from, textured with the capture (premultiplied RGBA). oldTexCoordIn: a
// replacement fade's old capture's homogeneous texture coordinates (ImpostorReplacementFade.h).

in vec3 positionWC; // world coordinates (metres)
in vec2 texCoordIn;
in vec3 oldTexCoordIn;

uniform mat4 WCVCMatrix;
uniform mat4 VCDCMatrix;

out vec2 texCoord;
out vec3 oldTexCoord;

void main()
{
  gl_Position = VCDCMatrix * (WCVCMatrix * vec4(positionWC, 1.0));
  texCoord = texCoordIn;
  oldTexCoord = oldTexCoordIn;
}
