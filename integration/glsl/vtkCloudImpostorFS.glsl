//VTK::System::Dec
// Cloud impostors: the captured premultiplied colour and alpha, times a cross-fade weight,
// blended ONE, ONE_MINUS_SRC_ALPHA like the splats it replaces.

//VTK::Output::Dec

in vec2 texCoord;

uniform sampler2D impostor;
uniform float weight;

void main()
{
  gl_FragData[0] = weight * texture(impostor, texCoord);
}
