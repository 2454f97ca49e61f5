// `--script FILE`: one command per line, driving the same state the UI edits, so every
// UI action can be tested headlessly. Lines are words separated by blanks; `#` starts a
// comment; blank lines are skipped. The whole file is checked before the window opens
// (a dry run against a copy of the state), so a bad line fails fast, naming FILE:LINE.
#pragma once

#include <string>
#include <vector>

#include "view_state.h"

namespace envlight::view {

struct ScriptLine {
  std::string file;
  int line = 0;
  std::vector<std::string> words;  // words[0] is the command
  std::string location() const { return file + ":" + std::to_string(line); }
};

// What the App must do after a command that is more than a state change.
struct ScriptAction {
  enum Kind { None, Frames, Screenshot, WindowShot, Quit, Wait, PrintStats, Resize } kind = None;
  int count = 0;     // Frames: how many; Resize: width
  int height = 0;    // Resize
  std::string path;  // Screenshot
};

// Reads and dry-runs FILE. Throws Error(Input, FILE) when it cannot be read and
// Error(Input, "FILE:LINE") for an unknown command or a bad argument.
std::vector<ScriptLine> loadScript(const std::string& path, const ViewState& initial);

// Applies one command to `state`; returns what else must happen. Throws Error(Usage)
// (no location; the caller adds it) for an unknown command or a bad argument.
ScriptAction applyCommand(const ScriptLine& line, ViewState& state);

// The command reference, one line per command (for --help-script and docs/viewer.md).
const std::vector<std::string>& scriptCommandHelp();

// Parses "x,y,z" (finite floats). Throws Error(Usage, what).
glm::dvec3 parseVector(const std::string& text, const std::string& what);

}  // namespace envlight::view
