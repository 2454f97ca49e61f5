#include "view_state.h"

#include "envlight/core/error.h"

namespace envlight::view {

namespace {
template <typename E, std::size_t N>
E parseName(const std::string& name, const char* const (&names)[N], const char* what) {
  std::string list;
  for (std::size_t i = 0; i < N; ++i) {
    if (name == names[i]) return E(i);
    list += (i ? ", " : "") + std::string(names[i]);
  }
  throwUsageError(what, "unknown value '" + name + "' (expected " + list + ")");
}
const char* const kModes[] = {"none", "ao", "aniso", "reference"};
const char* const kBackgrounds[] = {"map", "sh", "black"};
const char* const kCompare[] = {"off", "split", "error"};
}  // namespace

ViewMode parseViewMode(const std::string& name) {
  return parseName<ViewMode>(name, kModes, "mode");
}
std::string viewModeName(ViewMode mode) {
  return kModes[int(mode)];
}
Background parseBackground(const std::string& name) {
  return parseName<Background>(name, kBackgrounds, "background");
}
std::string backgroundName(Background background) {
  return kBackgrounds[int(background)];
}
CompareKind parseCompareKind(const std::string& name) {
  return parseName<CompareKind>(name, kCompare, "compare");
}
std::string compareKindName(CompareKind kind) {
  return kCompare[int(kind)];
}

}  // namespace envlight::view
