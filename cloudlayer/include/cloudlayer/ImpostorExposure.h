#pragma once
// How an impostor captured at one exposure is drawn at another (DESIGN.md §2 "Impostors"). A
// capture holds exposed colours: the splat shader writes exposure * colour * alpha, premultiplied,
// blended linearly (ONE, ONE_MINUS_SRC_ALPHA), so the texture's RGB is the capture exposure times
// the cloud's radiance and its alpha does not depend on the exposure. A new exposure makes the
// capture stale (the pass raises the cloud's shading version and the budget, ImpostorBudget.h,
// captures it again when it can); until then the stale texture is drawn with its RGB scaled by
// exposure / capture exposure, which gives the new exposure's colours up to 8-bit rounding and
// texels clipped at 1 during the capture. Drawn unscaled (before this rule) the nearest cloud of
// fair_weather_flyby, captured in the first metering render, was 25.3 dB against the splats for
// the three frames its recapture waited (gl_cloud_layer_test StaleExposure).
//
// A capture at exposure 0 holds no colour to scale: it cannot be drawn at an exposure > 0 (the
// pass draws the cloud as splats until the capture is redone).
#include <optional>

namespace cloudlayer
{

/// The factor on a capture's RGB (alpha unchanged) that shows at `exposure` an impostor captured
/// at `captureExposure`: exposure / captureExposure; 1 for equal exposures (0 included); empty
/// when captureExposure is 0 and exposure is not (nothing to scale). Throws InputError for a
/// negative or non-finite exposure.
std::optional<double> impostorExposureScale(double captureExposure, double exposure);

} // namespace cloudlayer
