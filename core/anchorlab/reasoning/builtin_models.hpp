#pragma once

#include <string>
#include <vector>

namespace anchorlab::reasoning {

/// A DDC model compiled into anchorlab from models/reasoning/.
struct BuiltinModel {
  /// "builtin:models/reasoning/NAME.pl", the name a model path may give.
  std::string name;
  const char* text = nullptr;
};

/// The shipped models (anchoring, occlusion, shell-game), in that order: each includes the one
/// before it.
const std::vector<BuiltinModel>& builtinModels();

/// The model `run` and the window use unless told otherwise: the shell-game model, which holds
/// the other two.
inline constexpr const char* kDefaultModelName = "builtin:models/reasoning/shell-game.pl";

}  // namespace anchorlab::reasoning
