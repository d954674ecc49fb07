#pragma once

#include <functional>
#include <memory>

#include <QString>
#include <QStringList>

#include <anchorlab/pipeline/percept_source.hpp>

namespace anchorlab::ui {

/// What the user chose to play from the window's File menu.
struct SourceRequest {
  enum class Kind {
    kScenario,      ///< a shipped scenario, by name
    kScenarioFile,  ///< a scenario file (JSON)
    kSequence,      ///< a recorded RGB-D sequence directory
    kPercepts,      ///< a percept file (JSON Lines)
    kBag,           ///< a rosbag in kinect2_bridge layout
  };
  Kind kind = Kind::kScenario;
  /// The name, file or directory.
  QString value;

  /// "scenario:shell-game", "scenario-file:/path", … for the settings and messages.
  QString toString() const;
  /// The inverse of toString(); false for text it did not write.
  static bool fromString(const QString& text, SourceRequest& request);
};

/// Makes the source for a request, with the window's configuration (perception, seed);
/// throws std::exception with a one-line message naming the file when it cannot.
using SourceFactory = std::function<std::unique_ptr<pipeline::PerceptSource>(const SourceRequest&)>;

}  // namespace anchorlab::ui
