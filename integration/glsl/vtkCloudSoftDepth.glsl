// Soft depth (cloudlayer/SoftDepth.h (1)): the fragment fades out over the fade distance in front
// of the opaque scene, whose depth (copied before the clouds) is sampled at this pixel; depths
// linearised as DepthPartitions.h's depthFromWindow, written as n f / (n + (1 - w)(f - n)) so
// that 1 - w keeps the depth buffer's digits. Compiled in only when on (CLOUD_SOFT_DEPTH defined
// by SoftDepthTexture.h's withSoftDepth, which puts this text
// in place of the shaders' //CLOUD::SoftDepth::Dec line): off, the shader is the one without it, at no cost.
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
