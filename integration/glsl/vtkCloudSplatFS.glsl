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

//CLOUD::SoftDepth::Dec (the soft depth: vtkCloudSoftDepth.glsl, by SoftDepthTexture.h's withSoftDepth)

void main()
{
  float x = tau * exp(-dot(offsetM, offsetM) / (2.0 * sigmaM * sigmaM));
  // 1 - exp(-x) loses its digits in float for tiny x: the series' first terms instead.
  float alpha = x < 1.0e-3 ? x * (1.0 - 0.5 * x) : 1.0 - exp(-x);
  gl_FragData[0] = (opacityScale * weight * softDepthWeight()) * vec4(exposure * colour * alpha, alpha);
}
