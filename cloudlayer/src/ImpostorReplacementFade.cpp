#include "cloudlayer/ImpostorReplacementFade.h"

#include <cmath>
#include <string>

#include "cloudlayer/CloudDrawMode.h"
#include "cloudlayer/Errors.h"

namespace cloudlayer
{

ImpostorReplacementWeights impostorReplacementWeights(
  double secondsSinceCapture, double fadeSeconds)
{
  if (!(fadeSeconds >= 0.0) || !std::isfinite(fadeSeconds))
  {
    throw InputError("impostor replacement fade: fadeSeconds: expected a finite number >= 0, found " +
      std::to_string(fadeSeconds));
  }
  if (std::isnan(secondsSinceCapture))
  {
    throw InputError("impostor replacement fade: secondsSinceCapture: expected a number, found nan");
  }
  ImpostorReplacementWeights w;
  w.newWeight = crossFadeWeight(secondsSinceCapture, fadeSeconds);
  w.oldWeight = 1.0 - w.newWeight;
  w.finished = fadeSeconds == 0.0 || secondsSinceCapture >= fadeSeconds;
  if (w.finished)
  {
    w.newWeight = 1.0;
    w.oldWeight = 0.0;
  }
  return w;
}

bool impostorCaptureWaitsForFade(bool fading, bool hasDrawableImpostor)
{
  return fading && hasDrawableImpostor;
}

} // namespace cloudlayer
