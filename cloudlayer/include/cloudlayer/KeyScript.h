#pragma once
// Scripted input for `sim_demo view --keys "..."`: keys held or pressed frame by frame, so that
// a test (or a reproducible demo) drives the viewer as a user would, with no X input.
//
// A script is items separated by commas, run one after another, each `KEY[:N]`:
//   - KEY a key name of the key map (ViewerKeyMap.h; letters in either case, `up`, `[`, `esc`),
//     optionally `shift+KEY` (held with shift);
//   - a held key (W, arrows, ...) is held for N frames (default 1);
//   - a pressed key (C, ], P, ...) is pressed N times (default 1), once a frame;
//   - `wait:N` does nothing for N frames.
//   e.g. `w:30,]:2,c,shift+a:10,wait:5,p`.
// N in [1, 100000]. Frames count from 0; frame F of the script is what the viewer applies
// before rendering its frame F.
#include <string>
#include <string_view>
#include <vector>

#include "cloudlayer/ViewerKeyMap.h"

namespace cloudlayer
{

struct KeyScriptItem
{
  std::string key;          ///< the key name ("w", "]"), empty for wait
  bool wait = false;        ///< `wait:N`
  bool shift = false;       ///< `shift+KEY`
  ViewerAction action = ViewerAction::Help; ///< the key's action (unused for wait)
  int count = 1;            ///< frames held, presses, or frames waited
};

/// What the script asks for on one frame.
struct KeyScriptFrame
{
  std::vector<ViewerAction> held;    ///< Fast included when shift is held
  std::vector<ViewerAction> pressed; ///< at most one press a frame
};

class KeyScript
{
public:
  KeyScript() = default;
  /// Parses `text` (an empty text is an empty script). Throws InputError
  /// `CONTEXT: item I 'ITEM': expected ..., found ...` naming the bad item (I from 1), with the
  /// nearest key name suggested for an unknown key.
  static KeyScript parse(std::string_view text, std::string_view context = "key script");

  const std::vector<KeyScriptItem>& items() const { return mItems; }
  /// Frames the script lasts (the sum of the counts).
  long long frames() const { return mFrames; }
  /// The input of frame `frame`; empty before 0 and from frames() on.
  KeyScriptFrame at(long long frame) const;

private:
  std::vector<KeyScriptItem> mItems;
  std::vector<long long> mStart; ///< first frame of each item
  long long mFrames = 0;
};

} // namespace cloudlayer
