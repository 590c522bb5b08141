// report.md of `sim_demo accuracy` (AccuracyStudy.h): the headline table, a table per group,
// where each default sits on its front, and the plots.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "cloudlayer/ParetoFront.h"

#include "AccuracyStudy.h"

namespace sim_demo
{

using nlohmann::ordered_json;

namespace
{
// How close to the best error a cheaper setting must come to be "as good" (the pick the report
// compares each default with): within 0.01 rel_rmse of the best, 1% of the image's RMS radiance
// (one or two 8-bit sRGB levels on a cloud's mid-tones). For the
// scattering group the references (ray marcher, Monte Carlo) are not candidates: they are the
// yardstick, not a real-time setting.
const cloudlayer::ParetoTolerance TOLERANCE{ 0.01, 0.0 };
// The same for the groups whose error is psnr_db (the cloud pass's, on -psnr_db): within 1 dB of
// the best PSNR (a 12% larger RMS error in 8-bit levels; above 40 dB, less than one level).
const cloudlayer::ParetoTolerance PSNR_TOLERANCE{ 1.0, 0.0 };
// Times within this fraction of each other are equal on this shared machine (medians of the
// CPU clock repeat to 1-2% between runs; see AccuracyStudy.cxx's TimeBase).
constexpr double NOISE_FRACTION = 0.05;

bool isPsnr(const ordered_json& row)
{
  return row.contains("psnr_db");
}

/// Smaller is better: rel_rmse or -psnr_db (accuracyRowError).
double errorOf(const ordered_json& row)
{
  return accuracyRowError(row);
}

/// "rel_rmse 0.0123" or "psnr 45.20 dB".
std::string errorText(const ordered_json& row)
{
  std::ostringstream s;
  s << std::fixed;
  if (isPsnr(row))
  {
    s << "psnr " << std::setprecision(2) << row["psnr_db"].get<double>() << " dB";
  }
  else
  {
    s << "rel_rmse " << std::setprecision(4) << row["rel_rmse"].get<double>();
  }
  return s.str();
}

/// The bare number of the error column (rel_rmse to 4 digits, psnr_db to 2).
std::string errorCell(const ordered_json& row)
{
  std::ostringstream s;
  s << std::fixed;
  if (isPsnr(row))
  {
    s << std::setprecision(2) << row["psnr_db"].get<double>() << " dB";
  }
  else
  {
    s << std::setprecision(4) << row["rel_rmse"].get<double>();
  }
  return s.str();
}

// Frame pacing: a cloud-pass setting whose flight outside the clouds has p99 above this many
// times its p50 stutters (issue #7's benchmark target for the flyby's outside segment; the inside
// segment has none), however cheap its mean.
constexpr double MAX_P99_OVER_P50 = 2.5;

bool pacedWithinTarget(const ordered_json& group, const ordered_json& row)
{
  // Inside a cloud there is no pacing target; with the capture budget lifted (the tolerance
  // group) the budget that paces the captures is not in force.
  const bool inside = group.contains("camera") && group["camera"].contains("inside_frames");
  const bool lifted = group.value("budget_lifted", false);
  if (inside || lifted || !row.contains("p99_ms") || !row.contains("p50_ms"))
  {
    return true;
  }
  const double p50 = row["p50_ms"].get<double>();
  return p50 > 0.0 && row["p99_ms"].get<double>() <= MAX_P99_OVER_P50 * p50;
}

bool isCandidate(const ordered_json& row)
{
  const std::string v = row["value"].is_string() ? row["value"].get<std::string>() : "";
  return !(
    row["setting"] == "scattering" && (v == "montecarlo" || v == "forward_model_ray_marched"));
}

std::string valueText(const ordered_json& v)
{
  if (v.is_string())
  {
    return v.get<std::string>();
  }
  if (v.is_number_integer() || v.is_number_unsigned())
  {
    return v.dump();
  }
  std::ostringstream s;
  s << v.get<double>();
  return s.str();
}

std::string fixed(double v, int digits)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

std::vector<const ordered_json*> rowsOf(const ordered_json& study, const std::string& setting)
{
  std::vector<const ordered_json*> rows;
  for (const auto& r : study["rows"])
  {
    if (r["setting"] == setting)
    {
      rows.push_back(&r);
    }
  }
  return rows;
}

struct Verdict
{
  const ordered_json* primaryDefault = nullptr; ///< the row whose value is the group's "default"
  const ordered_json* pick = nullptr;           ///< cheapest candidate front point within tolerance
  const ordered_json* best = nullptr;           ///< smallest error among candidates
};

Verdict judge(const ordered_json& group, const std::vector<const ordered_json*>& rows)
{
  Verdict v;
  std::vector<const ordered_json*> candidates;
  for (const ordered_json* r : rows)
  {
    if ((*r)["value"] == group["default"])
    {
      v.primaryDefault = r;
    }
    if (isCandidate(*r) && pacedWithinTarget(group, *r))
    {
      candidates.push_back(r);
    }
  }
  std::vector<cloudlayer::ParetoPoint> points;
  for (const ordered_json* r : candidates)
  {
    points.push_back({ (*r)["ms"].get<double>(), errorOf(*r) });
  }
  const bool psnr = !candidates.empty() && isPsnr(*candidates.front());
  if (const auto i = cloudlayer::cheapestWithinTolerance(points, psnr ? PSNR_TOLERANCE : TOLERANCE))
  {
    v.pick = candidates[*i];
  }
  for (const ordered_json* r : candidates)
  {
    if (!v.best || errorOf(*r) < errorOf(*v.best))
    {
      v.best = r;
    }
  }
  return v;
}

std::string plotFor(const std::vector<std::string>& plots, const std::string& name)
{
  return std::find(plots.begin(), plots.end(), name) != plots.end() ? name : "";
}

// Extra columns worth a glance, per group.
std::vector<std::pair<std::string, std::string>> extraColumns(const std::string& setting)
{
  if (setting == "raster")
  {
    return { { "pixel_m", "pixel (m)" }, { "rel_rmse_vs_finest", "rel_rmse vs finest raster" } };
  }
  if (setting == "shading_method")
  {
    return { { "readback_us_per_particle", "read-back us/particle" } };
  }
  if (setting == "particles")
  {
    return { { "rel_rmse_own_reference", "rel_rmse vs own reference" } };
  }
  if (setting == "scattering")
  {
    return { { "rel_rmse_noise_corrected", "rel_rmse, MC noise taken out" } };
  }
  if (setting == "gamma_sr")
  {
    return { { "f_gamma", "f_gamma" },
      { "rel_rmse_noise_corrected", "rel_rmse, MC noise taken out" },
      { "rel_rmse_with_octaves", "rel_rmse with octaves" } };
  }
  if (setting == "impostor_tolerance_deg" || setting == "regeneration_pixel_budget" ||
      setting == "impostor_max_resolution" || setting == "near_offscreen_scale")
  {
    return { { "psnr_min_db", "psnr min (dB)" },
      { "psnr_vs_finest_db", "psnr vs finest (dB)" },
      { "p50_ms", "p50 ms" },
      { "p99_ms", "p99 ms" },
      { "process_cpu_ms", "process CPU ms" },
      { "speedup_vs_splats", "splats ms / ms" },
      { "captures_per_frame", "captures / frame" },
      { "splat_clouds_per_frame", "splat clouds / frame" },
      { "largest_impostor_texels", "largest impostor" } };
  }
  if (setting == "reshade_threshold_deg")
  {
    return { { "reshades", "re-shades" },
      { "reshades_per_daylight_hour", "per daylight hour" },
      { "max_stale_angle_deg", "max stale angle (deg)" },
      { "worst_at_utc_h", "worst at UTC h" } };
  }
  return {};
}

std::string cell(const ordered_json& row, const std::string& key)
{
  if (!row.contains(key))
  {
    return "—";
  }
  const ordered_json& v = row[key];
  if (v.is_number_float())
  {
    return fixed(v.get<double>(), std::abs(v.get<double>()) >= 100.0 ? 1 : 4);
  }
  return valueText(v);
}

std::string verdictText(const ordered_json& group,
  const std::vector<const ordered_json*>& rows,
  const Verdict& v)
{
  std::ostringstream md;
  const std::string def = valueText(group["default"]);
  if (!v.primaryDefault)
  {
    md << "The default (" << def << ", " << group["default_of"].get<std::string>()
       << ") was not measured in this run.";
    return md.str();
  }
  const ordered_json& d = *v.primaryDefault;
  const double dMs = d["ms"].get<double>();
  const double dErr = errorOf(d);
  md << "**Default " << def << "** (" << group["default_of"].get<std::string>()
     << "): " << fixed(dMs, 2) << " ms, " << errorText(d) << ", ";
  if (d["pareto"].get<bool>())
  {
    md << "on the Pareto front. ";
  }
  else
  {
    md << "**off the Pareto front**: dominated by";
    bool onlyNoise = true;
    for (const ordered_json* r : rows)
    {
      const double ms = (*r)["ms"].get<double>();
      const double err = errorOf(*r);
      if (r != v.primaryDefault && ms <= dMs && err <= dErr && (ms < dMs || err < dErr))
      {
        md << " " << valueText((*r)["value"]) << " (" << fixed(ms, 2) << " ms, " << errorText(*r)
           << ")";
        onlyNoise = onlyNoise && ms >= 0.95 * dMs;
      }
    }
    md << (onlyNoise ? "; the times are within 5% of each other, i.e. within this machine's timing "
                       "noise: in "
                       "time they are equal, and the dominating value is the more accurate. "
                     : ". ");
  }
  // A setting whose values all cost the same (gamma): the front is decided by noise in ms.
  double lo = 0.0;
  double hi = 0.0;
  for (const ordered_json* r : rows)
  {
    if (isCandidate(*r))
    {
      const double ms = (*r)["ms"].get<double>();
      lo = lo == 0.0 ? ms : std::min(lo, ms);
      hi = std::max(hi, ms);
    }
  }
  if (lo > 0.0 && hi <= (1.0 + NOISE_FRACTION) * lo)
  {
    md << "Every value costs the same within timing noise (" << fixed(lo, 2) << " to "
       << fixed(hi, 2)
       << " ms): which of them the front holds is decided by that noise; read this setting by its "
          "error alone. ";
  }
  if (d.contains("rel_rmse_vs_finest"))
  {
    md << "Against the finest value's own image the default differs by rel_rmse "
       << fixed(d["rel_rmse_vs_finest"].get<double>(), 4) << " (its own share of the error). ";
  }
  if (v.pick)
  {
    const ordered_json& p = *v.pick;
    md << "The cheapest front value within the tolerance of the best error ("
       << errorText(*v.best) << " at " << valueText((*v.best)["value"]) << ") is **"
       << valueText(p["value"]) << "** (" << fixed(p["ms"].get<double>(), 2) << " ms, "
       << errorText(p);
    if (p.contains("rel_rmse_vs_finest"))
    {
      md << ", against the finest " << fixed(p["rel_rmse_vs_finest"].get<double>(), 4);
    }
    md << ")";
    const double pMs = p["ms"].get<double>();
    if (p["value"] == d["value"])
    {
      md << ": the default is that value, where the front levels off.";
    }
    else if (std::abs(pMs - dMs) <= NOISE_FRACTION * dMs)
    {
      md << ": as fast as the default within timing noise (" << 100.0 * NOISE_FRACTION
         << "%) and more accurate by " << fixed(dErr - errorOf(p), isPsnr(p) ? 2 : 4)
         << (isPsnr(p) ? " dB" : "")
         << ". Not changed here (the integrator decides).";
    }
    else if (pMs < dMs)
    {
      md << ": " << fixed(dMs / std::max(1e-9, pMs), 1)
         << "x cheaper than the default and as accurate by that rule. Not changed here (the "
            "integrator decides).";
    }
    else
    {
      md << ": more accurate than the default by more than the tolerance, at "
         << fixed(p["ms"].get<double>() / std::max(1e-9, dMs), 1)
         << "x its time. Not changed here (the integrator decides).";
    }
  }
  // The setting's own error, where the group's error has a floor (raster): the same rule on
  // rel_rmse against the finest value's image.
  if (d.contains("rel_rmse_vs_finest"))
  {
    std::vector<const ordered_json*> own;
    std::vector<cloudlayer::ParetoPoint> points;
    for (const ordered_json* r : rows)
    {
      if (r->contains("rel_rmse_vs_finest"))
      {
        own.push_back(r);
        points.push_back({ (*r)["ms"].get<double>(), (*r)["rel_rmse_vs_finest"].get<double>() });
      }
    }
    if (const auto i = cloudlayer::cheapestWithinTolerance(points, TOLERANCE))
    {
      const ordered_json& q = *own[*i];
      md << " By the setting's own error (rel_rmse against the finest value's image, the same "
            "tolerance) "
            "the cheapest value is **"
         << valueText(q["value"]) << "** (" << fixed(q["ms"].get<double>(), 2) << " ms, "
         << fixed(q["rel_rmse_vs_finest"].get<double>(), 4) << ")"
         << (q["value"] == d["value"] ? ": the default." : ".");
    }
  }
  // The same values with the scenes' octaves added (gamma): the error may run the other way.
  if (d.contains("rel_rmse_with_octaves") && v.pick && v.pick->contains("rel_rmse_with_octaves"))
  {
    const ordered_json* bestWith = nullptr;
    for (const ordered_json* r : rows)
    {
      if (r->contains("rel_rmse_with_octaves") &&
          (!bestWith || (*r)["rel_rmse_with_octaves"].get<double>() <
                          (*bestWith)["rel_rmse_with_octaves"].get<double>()))
      {
        bestWith = r;
      }
    }
    md << " With the octaves the scenes add, rel_rmse is "
       << fixed(d["rel_rmse_with_octaves"].get<double>(), 4) << " at the default and "
       << fixed((*v.pick)["rel_rmse_with_octaves"].get<double>(), 4) << " at "
       << valueText((*v.pick)["value"]) << "; the best with them is "
       << valueText((*bestWith)["value"]) << " ("
       << fixed((*bestWith)["rel_rmse_with_octaves"].get<double>(), 4) << ")"
       << ((*bestWith)["value"] == (*v.pick)["value"]
              ? "."
              : ": the two models pull this setting opposite ways.");
  }
  if (group.contains("default_why"))
  {
    md << "\n\nWhy the default is what it is (as documented): "
       << group["default_why"].get<std::string>() << ".";
  }
  return md.str();
}
} // namespace

std::string accuracyReportMarkdown(const ordered_json& study,
  const std::vector<std::string>& plots,
  const std::string& plotProblem)
{
  std::ostringstream md;
  md << "# Accuracy against time\n\n";
  md
    << "`sim_demo accuracy" << (study["quick"].get<bool>() ? " --quick" : "")
    << "`: every setting that trades time for accuracy, one row per value (`accuracy.json`). "
       "Time: ms on this machine, the median of several runs where a run is cheap (on the calling "
       "thread's CPU "
       "clock for CPU work, wall time for GPU work and the references; each group says which); "
       "error: "
       "rel_rmse (CONTRACTS.md §6) against each group's reference, or psnr_db (§6; larger is "
       "better) for the cloud pass groups, whose frames are compared with full-resolution splats. `pareto`: no other value of the "
       "same setting is both no slower and no less accurate (ParetoFront.h).\n\n";
  md << "- Run time: " << fixed(study["seconds"].get<double>(), 1) << " s";
  if (study.contains("load_average") && study["load_average"].is_array())
  {
    md << " (load average " << fixed(study["load_average"][0].get<double>(), 1) << " at the start, "
       << fixed(study["load_average"][1].get<double>(), 1) << " at the end, on "
       << study.value("cpus", 0) << " CPUs: wall times carry the other processes' load)";
  }
  if (study["quick"].get<bool>())
  {
    md << " (**--quick**: a reduced set on a small cloud and tiny images, for the tests; its "
          "figures are not the study's)";
  }
  md << "\n- GPU rows: "
     << (study["gl"].is_null()
            ? "not measured (" + study.value("gl_missing", std::string("no GL context")) + ")"
            : study["gl"]["renderer"].get<std::string>() + ", " +
                study["gl"]["version"].get<std::string>() + " (" +
                study["gl"]["backend"].get<std::string>() + ")")
     << "\n- The pick each default is compared with: the cheapest value on the front whose "
        "rel_rmse is within "
     << TOLERANCE.absoluteError
     << " of the group's best (1% of the image's RMS radiance), for the psnr_db groups within "
     << PSNR_TOLERANCE.absoluteError << " dB of the best PSNR and only among values whose "
        "flight outside the clouds with the budget in force keeps p99 within "
     << MAX_P99_OVER_P50 << "x p50 (issue #7's pacing target: a value that saves time by "
        "bunching its captures into a few frames stutters); the references "
        "themselves are not candidates. Where a group's error has a floor that no value of the "
        "setting removes "
        "(the splat model against the ray marcher), the rule says which values are as good as the "
        "best one, not "
        "how large each value's own error is: see the extra columns.\n\n";

  md << "## Headline\n\n| setting | default | ms | error | on the front | cheapest within "
        "tolerance | ms | error | best error (value) |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& group : study["settings"])
  {
    const std::string setting = group["setting"].get<std::string>();
    const Verdict v = judge(group, rowsOf(study, setting));
    md << "| " << setting << " | " << valueText(group["default"]) << " | ";
    if (v.primaryDefault)
    {
      md << fixed((*v.primaryDefault)["ms"].get<double>(), 2) << " | "
         << errorCell(*v.primaryDefault) << " | "
         << ((*v.primaryDefault)["pareto"].get<bool>() ? "yes" : "**no**") << " | ";
    }
    else
    {
      md << "— | — | — | ";
    }
    if (v.pick)
    {
      md << valueText((*v.pick)["value"]) << " | " << fixed((*v.pick)["ms"].get<double>(), 2)
         << " | " << errorCell(*v.pick) << " | ";
    }
    else
    {
      md << "— | — | — | ";
    }
    md << (v.best ? errorCell(*v.best) + " (" +
                      valueText((*v.best)["value"]) + ")"
                  : "—")
       << " |\n";
  }
  md << "\n";
  if (const std::string all = plotFor(plots, "accuracy.png"); !all.empty())
  {
    md << "![error against time, every setting](" << all << ")\n\n";
  }
  else if (plots.empty())
  {
    md << "Plots: not produced (" << plotProblem << ").\n\n";
  }

  for (const auto& group : study["settings"])
  {
    const std::string setting = group["setting"].get<std::string>();
    const auto rows = rowsOf(study, setting);
    md << "## " << group["title"].get<std::string>() << " (`" << setting << "`)\n\n";
    md << "- Cloud: " << group["cloud"].dump()
       << "\n- Camera: " << group["camera"]["how"].get<std::string>() << ", "
       << (group["camera"].contains("width")
              ? group["camera"]["width"].dump() + "x" + group["camera"]["height"].dump()
              : group["camera"]["size"].dump() + "x" + group["camera"]["size"].dump())
       << " px, fov "
       << group["camera"]["fov_deg"] << " deg\n- Sun: " << group["sun"].dump()
       << "\n- Reference: " << group["reference"].dump()
       << "\n- ms: " << group["ms_measures"].get<std::string>()
       << "\n- Error: " << group["error"].get<std::string>() << "\n";
    if (group.contains("renderer"))
    {
      md << "- GPU renderer: " << group["renderer"].get<std::string>() << "\n";
    }
    if (group.contains("missing"))
    {
      for (const auto& m : group["missing"])
      {
        md << "- Not measured: " << m["value"].get<std::string>() << " ("
           << m["why"].get<std::string>() << ")\n";
      }
    }
    const bool psnrGroup = group.value("error_key", std::string("rel_rmse")) == "psnr_db";
    md << "\n| value | ms | " << (psnrGroup ? "psnr_db" : "rel_rmse") << " |";
    const auto extras = extraColumns(setting);
    for (const auto& [key, title] : extras)
    {
      md << " " << title << " |";
    }
    md << " pareto | default |\n|---|---|---|";
    for (std::size_t i = 0; i < extras.size(); ++i)
    {
      md << "---|";
    }
    md << "---|---|\n";
    for (const ordered_json* r : rows)
    {
      md << "| " << valueText((*r)["value"]) << " | " << fixed((*r)["ms"].get<double>(), 2) << " | "
         << errorCell(*r) << " |";
      for (const auto& [key, title] : extras)
      {
        md << " " << cell(*r, key) << " |";
      }
      md << " " << ((*r)["pareto"].get<bool>() ? "**yes**" : "no") << " | "
         << ((*r)["default"].get<bool>()
                ? (r->contains("default_of") ? (*r)["default_of"].get<std::string>() : "default")
                : "")
         << " |\n";
    }
    md << "\n" << verdictText(group, rows, judge(group, rows)) << "\n\n";
    if (const std::string p = plotFor(plots, "accuracy_" + setting + ".png"); !p.empty())
    {
      md << "![" << setting << ": error against time](" << p << ")\n\n";
    }
  }

  if (!study["not_measured"].empty())
  {
    md << "## Not measured yet\n\n";
  }
  for (const auto& m : study["not_measured"])
  {
    md << "- `" << m["setting"].get<std::string>() << "` (" << m["values"].get<std::string>()
       << "): not measured yet (" << m["why"].get<std::string>() << ")\n";
  }
  md << "\n";
  return md.str();
}

} // namespace sim_demo
