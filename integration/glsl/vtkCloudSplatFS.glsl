//VTK::System::Dec
// Cloud splats: the exact column opacity of a Gaussian particle at image-plane offset rho,
// alpha = 1 - exp(-tau exp(-rho^2 / (2 s^2))), and the premultiplied source S_k alpha times the
// exposure. Blended ONE, ONE_MINUS_SRC_ALPHA, back to front: E = S alpha + (1 - alpha) E.

//VTK::Output::Dec

in vec2 offsetM;
flat in float sigmaM;
flat in float tau;
flat in vec3 colour;
flat in float weight; // near fade: blends between no particle (0) and the particle (1)

uniform float exposure;
uniform float opacityScale; // 1, or a cross-fade weight (colour and alpha alike)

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
  float x = tau * exp(-dot(offsetM, offsetM) / (2.0 * sigmaM * sigmaM));
  // 1 - exp(-x) loses its digits in float for tiny x: the series' first terms instead.
  float alpha = x < 1.0e-3 ? x * (1.0 - 0.5 * x) : 1.0 - exp(-x);
  gl_FragData[0] = (opacityScale * weight * softDepthWeight()) * vec4(exposure * colour * alpha, alpha);
}
