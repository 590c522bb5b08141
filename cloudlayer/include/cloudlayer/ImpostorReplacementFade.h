#pragma once
// The cross-fade when a cloud's impostor is replaced by a new capture (issue #7 item 2; DESIGN.md
// §2 "Impostors"). Without it the old texture is switched for the new one from one frame to the
// next: the parallax the old one lacked (up to the angular tolerance), a sharper texture, another
// shading or exposure all appear at once. With it both are drawn for `fadeSeconds` after the
// capture, blended linearly, L = w N + (1 - w) O of the two premultiplied captures (the pass draws
// one quad, the new one, and projects the old texture onto it from the eye, so that colour and
// alpha blend exactly), with w = crossFadeWeight(seconds since the capture, fadeSeconds)
// (CloudDrawMode.h: a smoothstep from 0 to 1).
//  - A fade starts only where there is something to fade from: the cloud had a drawable
//    impostor (ImpostorExposure.h), and the pool can keep the old texture beside the new one
//    without evicting another cloud's (ImpostorPool::fitsWithoutEviction); otherwise the switch
//    is hard, as without a fade.
//  - While a cloud's fade runs it is not captured again (impostorCaptureWaitsForFade): a new
//    capture would drop a texture in mid-fade and pop. Its request waits at most fadeSeconds;
//    a cloud with no drawable impostor never waits.
//  - When the fade ends the old texture returns to the pool's free list
//    (ImpostorPool::releaseDetached), so the pool holds at most one extra texture per fading
//    cloud, within its cap.

namespace cloudlayer
{

/// Default replacement fade (seconds): 6 frames at 30 frames/s.
inline constexpr double DEFAULT_IMPOSTOR_REPLACE_FADE_SECONDS = 0.2;

struct ImpostorReplacementWeights
{
  double newWeight = 1.0; ///< w, on the new capture
  double oldWeight = 0.0; ///< 1 - w, on the old one
  bool finished = true;   ///< the fade is over: the old texture can go back to the pool
};

/// The weights `secondsSinceCapture` after the new capture, over a fade of `fadeSeconds` (>= 0,
/// finite; 0 = no fade: finished at once). Before the capture (negative time) the old one alone.
/// Throws InputError for a bad fadeSeconds or a NaN time.
ImpostorReplacementWeights impostorReplacementWeights(
  double secondsSinceCapture, double fadeSeconds);

/// Whether a cloud's re-capture waits: true while its replacement fade runs (`fading`) and it
/// has a drawable impostor (`hasDrawableImpostor`); a cloud with nothing to draw never waits.
bool impostorCaptureWaitsForFade(bool fading, bool hasDrawableImpostor);

} // namespace cloudlayer
