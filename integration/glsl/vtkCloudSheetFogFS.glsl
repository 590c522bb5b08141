//VTK::System::Dec
// The in-cloud fog of a sheet (CloudSheetTiles.h) over the whole viewport: each pixel's distance
// from the scene's depth (the opaque scene; the sky's depth 1 is a path to the layer's edge),
// the part of that path inside the layer [baseZ, topZ] (inLayerPathLengthM), its transmittance
// T = exp(-extinction l) (fogTransmittance); drawn premultiplied, blended ONE,
// ONE_MINUS_SRC_ALPHA: L = T L_frame + (1 - T) L_fog (applySheetFog).

//VTK::Output::Dec

in vec2 texCoord; // vtkOpenGLQuadHelper's vertex shader: [0, 1] over the viewport

uniform sampler2D sceneDepth; // the viewport's depth, [0, 1]
uniform mat4 clipToView;      // inverse of the projection
uniform mat3 viewToWorld;     // the view's rotation, inverted
uniform float cameraZ;        // metres, world frame
uniform float baseZ;
uniform float topZ;
uniform float extinction;     // per metre
uniform vec3 fogColour;       // exposed

float inLayerPathLength(float z, float dz, float dist)
{
  if (dz == 0.0)
  {
    return (z >= baseZ && z <= topZ) ? dist : 0.0;
  }
  float t0 = (baseZ - z) / dz;
  float t1 = (topZ - z) / dz;
  float lo = max(0.0, min(t0, t1));
  float hi = min(dist, max(t0, t1));
  return max(0.0, hi - lo);
}

void main()
{
  float depth = texture(sceneDepth, texCoord).r;
  vec4 v = clipToView * vec4(2.0 * texCoord - 1.0, 2.0 * depth - 1.0, 1.0);
  vec3 p = v.xyz / v.w;
  vec3 dir = normalize(viewToWorld * p);
  float dist = depth >= 1.0 ? 1.0e30 : length(p);
  float t = exp(-extinction * inLayerPathLength(cameraZ, dir.z, dist));
  gl_FragData[0] = vec4((1.0 - t) * fogColour, 1.0 - t);
}
