// Settings remembered between runs: $XDG_CONFIG_HOME/envlight/view.json, else
// ~/.config/envlight/view.json. Everything in ViewState but the mesh and the
// environment map (given on the command line) and the animation position. A missing file
// is the defaults; a corrupt or partly invalid one is a warning, keeping what parsed.
#pragma once

#include <string>
#include <vector>

#include "view_state.h"

namespace envlight::view {

// Empty when neither XDG_CONFIG_HOME nor HOME is set.
std::string settingsPath();

// Applies the file's settings to `state`; problems are appended to `warnings`.
void loadSettings(const std::string& path, ViewState& state, std::vector<std::string>& warnings);

// Writes atomically (a temporary file renamed over the old one), creating the folder.
// Throws Error(Runtime) naming the file when it cannot.
void saveSettings(const std::string& path, const ViewState& state);

}  // namespace envlight::view
