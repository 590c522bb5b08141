#pragma once
// How an impostor captured at one exposure is drawn at another (DESIGN.md §2 "Impostors"). A
// capture holds exposed colours: the splat shader writes exposure * colour * alpha, premultiplied,
// blended linearly (ONE, ONE_MINUS_SRC_ALPHA), so the texture's RGB is the capture exposure times
// the cloud's radiance and its alpha does not depend on the exposure. A new exposure makes the
// capture stale (the pass raises the cloud's shading version and the budget, ImpostorBudget.h,
// captures it again when it can); until then the stale texture is drawn with its RGB scaled by
// exposure / capture exposure, which gives the new exposure's colours up to 8-bit rounding and
// texels clipped at 1 during the capture. Drawn unscaled (before this rule) the nearest cloud of
// fair_weather_flyby (sim_demo run, 640x360, llvmpipe), captured in the first of the two metering
// renders at less than half the metered exposure, drew the first three frames at 25.3 dB against
// mode splats (and darkened the second metering render, which metered 7.88 instead of 7.32; mode
// splats meters 7.30); scaled, 41.5, 40.6, 39.5 dB, then 40.2 dB once every impostor is fresh.
// gl_cloud_layer_test StaleExposureImpostorWaitingForTheBudgetAgreesWithTheFreshOne: 46-48 dB
// against the fresh capture, 23.5-30.2 dB unscaled.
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
