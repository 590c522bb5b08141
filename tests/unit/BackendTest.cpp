// Unit tests of cloudlayer/Backend.h: backend names and the selection rule
// (--backend flag > CLOUDLAYER_BACKEND > the scene's render.backend > auto).
#include "cloudlayer/Backend.h"

#include "cloudlayer/Errors.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace cloudlayer
{
// Readable names in gtest failure messages.
void PrintTo(BackendKind kind, std::ostream* os)
{
  *os << backendName(kind);
}
void PrintTo(BackendSource source, std::ostream* os)
{
  *os << backendSourceName(source);
}
} // namespace cloudlayer

namespace
{

using namespace std::string_literals;
using cloudlayer::BackendChoice;
using cloudlayer::BackendKind;
using cloudlayer::BackendRequests;
using cloudlayer::BackendSource;
using cloudlayer::InputError;
using cloudlayer::resolveBackend;

using Opt = std::optional<std::string>;
const Opt UNSET = std::nullopt;
using Kinds = std::vector<BackendKind>;
const Kinds HEADLESS_AUTO = { BackendKind::Egl, BackendKind::OSMesa };
const Kinds WINDOW_AUTO = { BackendKind::X };

// ---- names --------------------------------------------------------------------------------------

TEST(BackendName, EveryKind)
{
  EXPECT_EQ(cloudlayer::backendName(BackendKind::Egl), "egl");
  EXPECT_EQ(cloudlayer::backendName(BackendKind::OSMesa), "osmesa");
  EXPECT_EQ(cloudlayer::backendName(BackendKind::X), "x");
  EXPECT_EQ(cloudlayer::backendName(BackendKind::Auto), "auto");
}

TEST(BackendName, ParseRoundTrip)
{
  for (BackendKind kind : { BackendKind::Egl, BackendKind::OSMesa, BackendKind::X, BackendKind::Auto })
  {
    EXPECT_EQ(cloudlayer::parseBackendName(cloudlayer::backendName(kind)), kind);
  }
}

TEST(BackendName, ParseValid)
{
  EXPECT_EQ(cloudlayer::parseBackendName("egl"), BackendKind::Egl);
  EXPECT_EQ(cloudlayer::parseBackendName("osmesa"), BackendKind::OSMesa);
  EXPECT_EQ(cloudlayer::parseBackendName("x"), BackendKind::X);
  EXPECT_EQ(cloudlayer::parseBackendName("auto"), BackendKind::Auto);
}

TEST(BackendName, ParseRejectsAnythingButExactLowerCase)
{
  const std::string invalid[] = {
    "", "EGL", "Egl", "OSMesa", "X", "AUTO", "Auto", " egl", "egl ", "egl\n", "\tx",
    "x11", "glx", "wayland", "vulkan", "osmesa2", "os mesa", "e", "eg", "autox", "default", "none",
    "egl\0"s, "\0egl"s, "egl,osmesa", "\xC3\xA9gl",
  };
  for (const std::string& name : invalid)
  {
    EXPECT_EQ(cloudlayer::parseBackendName(name), std::nullopt) << "'" << cloudlayer::escapeForMessage(name) << "'";
  }
}

TEST(BackendSourceName, EverySource)
{
  EXPECT_EQ(cloudlayer::backendSourceName(BackendSource::Flag), "--backend");
  EXPECT_EQ(cloudlayer::backendSourceName(BackendSource::Environment), "CLOUDLAYER_BACKEND");
  EXPECT_EQ(cloudlayer::backendSourceName(BackendSource::Scene), "the scene's render.backend");
  EXPECT_EQ(cloudlayer::backendSourceName(BackendSource::Default), "the default");
}

// ---- resolveBackend: reference table --------------------------------------------------------

struct ResolveCase
{
  const char* name;
  Opt flag;
  Opt environment;
  Opt scene;
  bool window;
  BackendKind requested;
  BackendSource source;
  Kinds candidates;
};

void PrintTo(const ResolveCase& c, std::ostream* os)
{
  *os << c.name;
}

class ResolveBackendTable : public testing::TestWithParam<ResolveCase>
{
};

TEST_P(ResolveBackendTable, MatchesReference)
{
  const ResolveCase& c = GetParam();
  const BackendChoice choice = resolveBackend(BackendRequests{ c.flag, c.environment, c.scene, c.window });
  EXPECT_EQ(choice.requested, c.requested);
  EXPECT_EQ(choice.source, c.source);
  EXPECT_EQ(choice.candidates, c.candidates);
}

const ResolveCase RESOLVE_CASES[] = {
  // Nothing given: the default, auto.
  { "NothingHeadless", UNSET, UNSET, UNSET, false, BackendKind::Auto, BackendSource::Default, HEADLESS_AUTO },
  { "NothingWindow", UNSET, UNSET, UNSET, true, BackendKind::Auto, BackendSource::Default, WINDOW_AUTO },

  // Each level alone.
  { "FlagOnlyEgl", "egl", UNSET, UNSET, false, BackendKind::Egl, BackendSource::Flag, { BackendKind::Egl } },
  { "FlagOnlyOsmesa", "osmesa", UNSET, UNSET, false, BackendKind::OSMesa, BackendSource::Flag, { BackendKind::OSMesa } },
  { "FlagOnlyX", "x", UNSET, UNSET, false, BackendKind::X, BackendSource::Flag, { BackendKind::X } },
  { "EnvironmentOnlyOsmesa", UNSET, "osmesa", UNSET, false, BackendKind::OSMesa, BackendSource::Environment, { BackendKind::OSMesa } },
  { "SceneOnlyEgl", UNSET, UNSET, "egl", false, BackendKind::Egl, BackendSource::Scene, { BackendKind::Egl } },

  // Precedence: flag > environment > scene.
  { "FlagBeatsEnvironmentAndScene", "egl", "osmesa", "x", false, BackendKind::Egl, BackendSource::Flag, { BackendKind::Egl } },
  { "FlagBeatsScene", "osmesa", UNSET, "egl", false, BackendKind::OSMesa, BackendSource::Flag, { BackendKind::OSMesa } },
  { "EnvironmentBeatsScene", UNSET, "osmesa", "x", false, BackendKind::OSMesa, BackendSource::Environment, { BackendKind::OSMesa } },

  // `auto` at a level wins that level and does not fall through to lower levels.
  { "FlagAutoBeatsEnvironment", "auto", "osmesa", "x", false, BackendKind::Auto, BackendSource::Flag, HEADLESS_AUTO },
  { "FlagAutoWindow", "auto", "egl", UNSET, true, BackendKind::Auto, BackendSource::Flag, WINDOW_AUTO },
  { "EnvironmentAutoBeatsScene", UNSET, "auto", "egl", false, BackendKind::Auto, BackendSource::Environment, HEADLESS_AUTO },
  { "SceneAutoHeadless", UNSET, UNSET, "auto", false, BackendKind::Auto, BackendSource::Scene, HEADLESS_AUTO },
  { "SceneAutoWindow", UNSET, UNSET, "auto", true, BackendKind::Auto, BackendSource::Scene, WINDOW_AUTO },

  // An empty environment value counts as unset.
  { "EmptyEnvironmentFallsToScene", UNSET, "", "x", false, BackendKind::X, BackendSource::Scene, { BackendKind::X } },
  { "EmptyEnvironmentFallsToDefault", UNSET, "", UNSET, false, BackendKind::Auto, BackendSource::Default, HEADLESS_AUTO },
  { "EmptyEnvironmentFallsToDefaultWindow", UNSET, "", UNSET, true, BackendKind::Auto, BackendSource::Default, WINDOW_AUTO },
  { "FlagBeatsEmptyEnvironment", "egl", "", "x", false, BackendKind::Egl, BackendSource::Flag, { BackendKind::Egl } },

  // An explicit backend is honoured as the only candidate whatever the command kind.
  { "ExplicitEglForWindowCommand", "egl", UNSET, UNSET, true, BackendKind::Egl, BackendSource::Flag, { BackendKind::Egl } },
  { "ExplicitXForHeadlessCommand", UNSET, "x", UNSET, false, BackendKind::X, BackendSource::Environment, { BackendKind::X } },
  { "SceneOsmesaForWindowCommand", UNSET, UNSET, "osmesa", true, BackendKind::OSMesa, BackendSource::Scene, { BackendKind::OSMesa } },

  // Levels below the winner are not examined, so their unknown names do not matter.
  { "FlagWinsOverUnknownLowerLevels", "x", "vulkan", "metal", false, BackendKind::X, BackendSource::Flag, { BackendKind::X } },
  { "EnvironmentWinsOverUnknownScene", UNSET, "egl", "EGL", false, BackendKind::Egl, BackendSource::Environment, { BackendKind::Egl } },
  { "FlagAutoWinsOverUnknownScene", "auto", UNSET, "d3d", true, BackendKind::Auto, BackendSource::Flag, WINDOW_AUTO },
};

std::string resolveCaseName(const testing::TestParamInfo<ResolveCase>& info)
{
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Reference, ResolveBackendTable, testing::ValuesIn(RESOLVE_CASES), resolveCaseName);

// ---- resolveBackend: unknown names ----------------------------------------------------------

struct UnknownCase
{
  const char* name;
  Opt flag;
  Opt environment;
  Opt scene;
  std::string message;
};

void PrintTo(const UnknownCase& c, std::ostream* os)
{
  *os << c.name;
}

class ResolveBackendUnknown : public testing::TestWithParam<UnknownCase>
{
};

TEST_P(ResolveBackendUnknown, ThrowsInputErrorNamingTheLevel)
{
  const UnknownCase& c = GetParam();
  for (bool window : { false, true })
  {
    try
    {
      resolveBackend(BackendRequests{ c.flag, c.environment, c.scene, window });
      ADD_FAILURE() << "expected InputError (window " << window << ")";
    }
    catch (const InputError& e)
    {
      EXPECT_EQ(std::string(e.what()), c.message);
    }
  }
}

const UnknownCase UNKNOWN_CASES[] = {
  { "FlagUnknown", "vulkan", UNSET, UNSET,
    "error: unknown backend 'vulkan' from --backend: expected one of egl, osmesa, x, auto" },
  { "FlagUnknownOverValidLowerLevels", "EGL", "egl", "osmesa",
    "error: unknown backend 'EGL' from --backend: expected one of egl, osmesa, x, auto" },
  { "FlagEmptyIsGivenAndUnknown", "", "egl", UNSET,
    "error: unknown backend '' from --backend: expected one of egl, osmesa, x, auto" },
  { "EnvironmentUnknown", UNSET, "x11", "egl",
    "error: unknown backend 'x11' from CLOUDLAYER_BACKEND: expected one of egl, osmesa, x, auto" },
  { "EnvironmentWhitespaceIsNotEmpty", UNSET, " ", UNSET,
    "error: unknown backend ' ' from CLOUDLAYER_BACKEND: expected one of egl, osmesa, x, auto" },
  { "SceneUnknown", UNSET, UNSET, "metal",
    "error: unknown backend 'metal' from the scene's render.backend: expected one of egl, osmesa, x, auto" },
  { "SceneUnknownUnderEmptyEnvironment", UNSET, "", "Auto",
    "error: unknown backend 'Auto' from the scene's render.backend: expected one of egl, osmesa, x, auto" },
  { "SceneEmptyIsGivenAndUnknown", UNSET, UNSET, "",
    "error: unknown backend '' from the scene's render.backend: expected one of egl, osmesa, x, auto" },
  { "NameIsEscaped", "e\ngl\xFF", UNSET, UNSET,
    "error: unknown backend 'e\\x0agl\\xff' from --backend: expected one of egl, osmesa, x, auto" },
};

std::string unknownCaseName(const testing::TestParamInfo<UnknownCase>& info)
{
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Reference, ResolveBackendUnknown, testing::ValuesIn(UNKNOWN_CASES), unknownCaseName);

// ---- resolveBackend: every combination against an independent model ------------------------

TEST(ResolveBackend, EveryCombinationMatchesModel)
{
  const Opt values[] = { UNSET, ""s, "egl"s, "osmesa"s, "x"s, "auto"s, "bogus"s };
  int combinations = 0;
  for (const Opt& flag : values)
  {
    for (const Opt& environment : values)
    {
      for (const Opt& scene : values)
      {
        for (bool window : { false, true })
        {
          ++combinations;
          // The model: the first level that is given (a non-empty environment value) wins.
          Opt winner;
          BackendSource source = BackendSource::Default;
          if (flag)
          {
            winner = flag;
            source = BackendSource::Flag;
          }
          else if (environment && !environment->empty())
          {
            winner = environment;
            source = BackendSource::Environment;
          }
          else if (scene)
          {
            winner = scene;
            source = BackendSource::Scene;
          }
          const std::optional<BackendKind> requested =
            winner ? cloudlayer::parseBackendName(*winner) : std::optional<BackendKind>(BackendKind::Auto);

          const BackendRequests requests{ flag, environment, scene, window };
          SCOPED_TRACE(testing::Message() << "flag=" << flag.value_or("<unset>") << " env="
                                          << environment.value_or("<unset>") << " scene="
                                          << scene.value_or("<unset>") << " window=" << window);
          if (!requested)
          {
            EXPECT_THROW(resolveBackend(requests), InputError);
            continue;
          }
          const BackendChoice choice = resolveBackend(requests);
          EXPECT_EQ(choice.source, source);
          EXPECT_EQ(choice.requested, *requested);
          const Kinds expected = *requested != BackendKind::Auto ? Kinds{ *requested }
            : window                                            ? WINDOW_AUTO
                                                                : HEADLESS_AUTO;
          EXPECT_EQ(choice.candidates, expected);
          EXPECT_EQ(std::count(choice.candidates.begin(), choice.candidates.end(), BackendKind::Auto), 0);
        }
      }
    }
  }
  EXPECT_EQ(combinations, 7 * 7 * 7 * 2);
}

TEST(ResolveBackend, DefaultConstructedRequestsAreHeadlessAuto)
{
  const BackendChoice choice = resolveBackend(BackendRequests{});
  EXPECT_EQ(choice.requested, BackendKind::Auto);
  EXPECT_EQ(choice.source, BackendSource::Default);
  EXPECT_EQ(choice.candidates, HEADLESS_AUTO);
}

} // namespace
