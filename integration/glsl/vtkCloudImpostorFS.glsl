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

// Soft depth (cloudlayer/SoftDepth.h (1)): the fragment fades out over the fade distance in front
// of the opaque scene, whose depth (copied before the clouds) is sampled at this pixel; depths
// linearised as DepthPartitions.h's depthFromWindow, written as n f / (n + (1 - w)(f - n)) so
// that 1 - w keeps the depth buffer's digits. Compiled in only when on (CLOUD_SOFT_DEPTH defined
// by SoftDepthTexture.h's withSoftDepth): off, the shader is the one without it, at no cost.
#ifdef CLOUD_SOFT_DEPTH
uniform sampler2D sceneDepth;
uniform vec4 softDepthTexel; // texel = gl_FragCoord.xy * zw + xy
uniform vec3 softDepthRange; // near, far (metres), 1 / fade distance

float softDepthPlanar(float w)
{
  float n = softDepthRange.x;
  float f = softDepthRange.y;
  return n * f / (n + (1.0 - w) * (f - n));
}

float softDepthWeight()
{
  ivec2 texel = ivec2(gl_FragCoord.xy * softDepthTexel.zw + softDepthTexel.xy);
  texel = clamp(texel, ivec2(0), textureSize(sceneDepth, 0) - ivec2(1));
  float scene = softDepthPlanar(texelFetch(sceneDepth, texel, 0).r);
  float fragment = softDepthPlanar(gl_FragCoord.z);
  return clamp((scene - fragment) * softDepthRange.z, 0.0, 1.0);
}
#else
float softDepthWeight()
{
  return 1.0;
}
#endif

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
