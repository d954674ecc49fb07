// anchorlab: the command line dispatches to a verb; everything else lives in core/ and ui/.
#include <utility>

#include <QCoreApplication>
#include <QStringList>

#include "boundary_command.hpp"
#include "config_command.hpp"
#include "eval_perception_command.hpp"
#include "eval_reasoning_command.hpp"
#include "eval_tracking_command.hpp"
#include "generate_command.hpp"
#include "gui_command.hpp"
#include "label_command.hpp"
#include "labels_command.hpp"
#include "record_command.hpp"
#include "ros_inputs.hpp"
#include "run_command.hpp"
#include "train_classifier_command.hpp"
#include "train_command.hpp"

int main(int argc, char** argv) {
  const QString verb = argc > 1 ? QString(argv[1]) : QString();
  using Verb = int (*)(const QStringList&);
  const std::pair<const char*, Verb> kVerbs[] = {
      {"run", anchorlab::app::runCommand},
      {"config", anchorlab::app::configCommand},
      {"label", anchorlab::app::labelCommand},
      {"labels", anchorlab::app::labelsCommand},
      {"train", anchorlab::app::trainCommand},
      {"train-classifier", anchorlab::app::trainClassifierCommand},
      {"boundary", anchorlab::app::boundaryCommand},
      {"record", anchorlab::app::recordCommand},
      {"generate", anchorlab::app::generateCommand},
      {"export", anchorlab::app::exportCommand},
      {"ros", anchorlab::app::rosNodeCommand},
      {"eval-perception", anchorlab::app::evalPerceptionCommand},
      {"eval-reasoning", anchorlab::app::evalReasoningCommand},
      {"eval-tracking", anchorlab::app::evalTrackingCommand}};
  for (const auto& [name, command] : kVerbs) {
    if (verb == name) {
      // Headless verbs need no display: a QCoreApplication is enough for argument parsing.
      QCoreApplication application(argc, argv);
      return command(QCoreApplication::arguments());
    }
  }
  return anchorlab::app::guiCommand(argc, argv);
}
