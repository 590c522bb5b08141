//VTK::System::Dec
// Cloud splats (pass 2, DESIGN.md §2): one camera-facing quad per particle instance. The quad
// lies in the image plane at the particle's view depth, so a point offset by (u, v) metres from
// the centre projects (u, v) * f / depth pixels away from the projected centre: the mapping of
// the CPU reference (compositeSplats).

in vec2 cornerIn;     // per vertex: (-1, -1), (1, -1), (-1, 1), (1, 1)
in vec3 centreWC;     // per instance: particle centre, world coordinates (metres)
in vec3 shapeIn;      // per instance: quad half-size (m), sigma (m), tau
in vec3 colourIn;     // per instance: S_k, linear radiance for a sun of irradiance 1
in float weightIn;    // per instance: near fade weight (NearSplatFade.h), 1 for none

uniform mat4 WCVCMatrix;
uniform mat4 VCDCMatrix;

out vec2 offsetM;     // metres from the centre, in the image plane
flat out float sigmaM;
flat out float tau;
flat out vec3 colour;
flat out float weight;

void main()
{
  vec4 centreVC = WCVCMatrix * vec4(centreWC, 1.0);
  offsetM = cornerIn * shapeIn.x;
  gl_Position = VCDCMatrix * vec4(centreVC.xyz / centreVC.w + vec3(offsetM, 0.0), 1.0);
  sigmaM = shapeIn.y;
  tau = shapeIn.z;
  colour = colourIn;
  weight = weightIn;
}
