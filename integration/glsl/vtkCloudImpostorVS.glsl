//VTK::System::Dec
// Cloud impostors (DESIGN.md §2, SkyWorks): a quad through the cloud's centre, facing the eye it
// was captured from, textured with the capture (premultiplied RGBA).

in vec3 positionWC; // world coordinates (metres)
in vec2 texCoordIn;

uniform mat4 WCVCMatrix;
uniform mat4 VCDCMatrix;

out vec2 texCoord;

void main()
{
  gl_Position = VCDCMatrix * (WCVCMatrix * vec4(positionWC, 1.0));
  texCoord = texCoordIn;
}
