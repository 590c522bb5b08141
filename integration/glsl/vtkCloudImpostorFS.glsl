//VTK::System::Dec
// Cloud impostors: the captured premultiplied colour and alpha, times a cross-fade weight,
// blended ONE, ONE_MINUS_SRC_ALPHA like the splats it replaces. The colour (not the alpha) is
// scaled by colourScale: the exposure now over the exposure at capture (ImpostorExposure.h).
// During a replacement fade (ImpostorReplacementFade.h, newWeight < 1) the old capture, projected
// onto this quad (oldTexCoord homogeneous), is blended in linearly: newWeight N + (1 - newWeight) O.

//VTK::Output::Dec

in vec2 texCoord;
in vec3 oldTexCoord;

uniform sampler2D impostor;
uniform sampler2D oldImpostor;
uniform float weight;
uniform float colourScale;
uniform float newWeight;
uniform float oldColourScale;

//CLOUD::SoftDepth::Dec (the soft depth: vtkCloudSoftDepth.glsl, by SoftDepthTexture.h's withSoftDepth)

void main()
{
  vec4 captured = texture(impostor, texCoord);
  vec4 colour = vec4(colourScale * captured.rgb, captured.a);
  if (newWeight < 1.0)
  {
    vec4 old = vec4(0.0);
    if (oldTexCoord.z > 0.0)
    {
      vec2 uv = oldTexCoord.xy / oldTexCoord.z;
      if (all(greaterThanEqual(uv, vec2(0.0))) && all(lessThanEqual(uv, vec2(1.0))))
      {
        vec4 o = texture(oldImpostor, uv);
        old = vec4(oldColourScale * o.rgb, o.a);
      }
    }
    colour = newWeight * colour + (1.0 - newWeight) * old;
  }
  gl_FragData[0] = (weight * softDepthWeight()) * colour;
}
