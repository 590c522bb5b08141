//VTK::System::Dec
// Cloud impostors: the captured premultiplied colour and alpha, times a cross-fade weight,
// blended ONE, ONE_MINUS_SRC_ALPHA like the splats it replaces. The colour (not the alpha) is
// scaled by colourScale: the exposure now over the exposure at capture (ImpostorExposure.h).

//VTK::Output::Dec

in vec2 texCoord;

uniform sampler2D impostor;
uniform float weight;
uniform float colourScale;

void main()
{
  vec4 captured = texture(impostor, texCoord);
  gl_FragData[0] = weight * vec4(colourScale * captured.rgb, captured.a);
}
