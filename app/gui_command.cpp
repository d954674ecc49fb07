#include "gui_command.hpp"

#include <cstdio>
#include <exception>
#include <limits>
#include <memory>
#include <optional>

#include <QApplication>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QProcess>

#include <anchorlab/common/error.hpp>
#include <anchorlab/common/version.hpp>
#include <anchorlab/sim/builtin_scenarios.hpp>
#include <anchorlab/ui/main_window.hpp>
#include <anchorlab/ui/replay_controller.hpp>
#include <anchorlab/ui/scene_view.hpp>
#include <anchorlab/ui/snapshot_types.hpp>

#include "app_options.hpp"
#include "reasoning_inputs.hpp"
#include "ros_inputs.hpp"

namespace anchorlab::app {

namespace {

void configureParser(QCommandLineParser& parser) {
  parser.setApplicationDescription(
      "anchorlab: perceptual anchoring with relational object tracking.\n\n"
      "Without a verb, opens the main window and plays the input.\n"
      "Verbs:\n"
      "  run     play the input headless, print a summary, write a report (anchorlab run --help)\n"
      "  config  check a configuration and print every key in force (anchorlab config --help)\n"
      "  label   label decisions on simulated scenarios into a label store (anchorlab label "
      "--help)\n"
      "  labels  a label store's contents; CSV import / export, merging (anchorlab labels "
      "--help)\n"
      "  train   train and evaluate matchers on label stores (anchorlab train --help)\n"
      "  boundary  draw a matcher's decision boundary as PNG (anchorlab boundary --help)\n"
      "  train-classifier  train and evaluate the feature classifier on labelled segments "
      "(anchorlab train-classifier --help)\n"
      "  record  render a scenario into a PCD/PNG sequence directory (anchorlab record "
      "--help)\n"
      "  generate  write a seeded shell-game variant as a scenario file (anchorlab generate "
      "--help)\n"
      "  export  write a scenario as a rosbag in kinect2_bridge layout (anchorlab export "
      "--help)\n"
      "  eval-perception  score the segmentation against the simulator's truth (anchorlab "
      "eval-perception --help)\n"
      "  eval-reasoning   the results tables with and without the DDC reasoner (anchorlab "
      "eval-reasoning --help)\n"
      "  eval-tracking    MOTA, IDF1 and the shell game's answers over the shipped scenarios and "
      "generated games (anchorlab eval-tracking --help)");
  parser.addHelpOption();
  parser.addVersionOption();
  addCommonOptions(parser);
  addReasoningOptions(parser);
  parser.addOption(
      {"speed", "Playback speed relative to stream time (0 = as fast as possible).", "FACTOR"});
  parser.addOption({"exit-at-end", "Quit once the whole input has been played (scripted runs)."});
  parser.addOption({"stats",
                    "Append the run's figures to FILE once a minute, a JSON line each (frames, "
                    "skipped frames, per-stage times, resident memory, the history's size; "
                    "README \"Soak\").",
                    "FILE"});
  parser.addOption({"screenshot",
                    "Play, save the whole window to FILE (PNG) once --after SECONDS of stream "
                    "time have been shown, and quit (works offscreen, with the 3-D stand-in).",
                    "FILE"});
  parser.addOption({"export-anchors",
                    "With --screenshot: also save the anchors of the frame shown to FILE (JSON, "
                    "resources/schemas/anchors.schema.json).",
                    "FILE"});
  parser.addOption({"labels",
                    "Label store (SQLite, created when absent) the window's annotation writes "
                    "to; Annotate ▸ Label store… chooses one too.",
                    "FILE"});
  parser.addOption({"annotator", "Name written with every label (default: $USER).", "NAME"});
  parser.addOption({"query",
                    "Fill the window's query box with GOAL (e.g. 'under(block-1, C)'), asked "
                    "after every frame.",
                    "GOAL"});
  parser.addOption(
      {"after", "Stream time of the --screenshot, seconds (default: the last frame).", "SECONDS"});
  parser.addOption({"monitor",
                    "Monitor mode: show a remote `anchorlab ros` node's snapshots, images and "
                    "particles live from the ROS master of ROS_MASTER_URI, and annotate against "
                    "it (labels are stored here, --labels)."});
  parser.addOption({"namespace", "With --monitor: the node's namespace (default /anchorlab).", "NS",
                    "/anchorlab"});
}

/// The sources File ▸ Open makes, with the configuration, perception and seed of the command
/// line, and its kinect2_bridge topics for bags (`parser` must outlive the factory).
ui::SourceFactory sourceFactory(const config::StageParams& params, const std::string& perception,
                                std::optional<std::uint64_t> seed,
                                const QCommandLineParser* parser) {
  return [params, perception, seed,
          parser](const ui::SourceRequest& request) -> std::unique_ptr<pipeline::PerceptSource> {
    using Kind = ui::SourceRequest::Kind;
    const InputKind kind = request.kind == Kind::kBag        ? InputKind::kBag
                           : request.kind == Kind::kSequence ? InputKind::kSequence
                           : request.kind == Kind::kPercepts ? InputKind::kPercepts
                                                             : InputKind::kScenario;
    // The command line's --seed redraws the scenarios opened later, and only those.
    return openInput({kind, request.value.toStdString()}, params, perception,
                     kind == InputKind::kScenario ? seed : std::nullopt, *parser);
  };
}

QStringList shippedScenarioNames() {
  QStringList names;
  for (const std::string& name : sim::builtinScenarioNames()) {
    names << QString::fromStdString(name);
  }
  return names;
}

/// The window's own `anchorlab ros` node for --ros: the anchoring runs there, on the live
/// topics, and the window monitors it (so its worker never blocks on the camera, and RViz sees
/// the node's markers too). The node gets the window's configuration, matcher, reasoning and
/// camera options, and a namespace of its own; it is stopped when the window closes.
std::unique_ptr<QProcess> startWindowNode(const QCommandLineParser& parser, const QString& ns) {
  QStringList arguments = {"ros", "--namespace", ns, "--parent-pid",
                           QString::number(QCoreApplication::applicationPid())};
  for (const char* option : {"config", "matcher", "reasoning-model", "particles", "threads",
                             "kinect2-base", "resolution"}) {
    if (parser.isSet(option)) {
      arguments << QStringLiteral("--%1").arg(option) << parser.value(option);
    }
  }
  if (parser.isSet("no-reasoning")) {
    arguments << "--no-reasoning";
  }
  auto node = std::make_unique<QProcess>();
  node->setProcessChannelMode(QProcess::ForwardedChannels);
  node->start(QCoreApplication::applicationFilePath(), arguments);
  if (!node->waitForStarted(10000)) {
    throw InputError("--ros: could not start `anchorlab ros`: " +
                     node->errorString().toStdString());
  }
  return node;
}

/// Stops the window's node (SIGTERM, which it handles), for certain after 5 s.
void stopWindowNode(QProcess& node) {
  node.terminate();
  if (!node.waitForFinished(5000)) {
    node.kill();
    node.waitForFinished(2000);
  }
}

bool asksForHelpOrVersion(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const QString argument(argv[i]);
    if (argument == "-h" || argument == "--help" || argument == "--help-all" || argument == "-v" ||
        argument == "--version") {
      return true;
    }
  }
  return false;
}

// QApplication aborts the process when no display can be opened; say what to do instead.
bool hasDisplay() {
  return qEnvironmentVariableIsSet("DISPLAY") || qEnvironmentVariableIsSet("WAYLAND_DISPLAY") ||
         qEnvironmentVariableIsSet("QT_QPA_PLATFORM");
}

}  // namespace

int guiCommand(int argc, char** argv) {
  if (asksForHelpOrVersion(argc, argv)) {
    QCoreApplication application(argc, argv);
    QCoreApplication::setApplicationVersion(versionString());
    QCommandLineParser parser;
    configureParser(parser);
    parser.process(application);  // prints help or version and exits
    return 0;
  }
  if (!hasDisplay()) {
    std::fprintf(stderr,
                 "anchorlab: no display (DISPLAY is not set); run headless with `anchorlab run`, "
                 "or set QT_QPA_PLATFORM=offscreen\n");
    return 2;
  }
  // VTK's OpenGL widget needs its surface format as the default before the application exists.
  ui::SceneView::prepareSurfaceFormat();
  QApplication application(argc, argv);
  QApplication::setOrganizationName("anchorlab");
  QApplication::setApplicationName("anchorlab");
  QApplication::setApplicationVersion(versionString());
  QCommandLineParser parser;
  configureParser(parser);
  parser.process(application);
  if (!parser.positionalArguments().isEmpty()) {
    std::fprintf(stderr, "anchorlab: unknown verb '%s' (see anchorlab --help)\n",
                 qPrintable(parser.positionalArguments().first()));
    return 2;
  }
  try {
    // Live topics: the window starts a node of its own and monitors it.
    std::unique_ptr<QProcess> node;
    QString ns = parser.value("namespace");
    if (parser.isSet("ros") && !parser.isSet("monitor")) {
      ns = QStringLiteral("/anchorlab_window_%1").arg(QCoreApplication::applicationPid());
      node = startWindowNode(parser, ns);
    }
    const bool monitor = parser.isSet("monitor") || node;
    CommonInputs inputs;
    if (monitor) {
      // The node has the input, the matcher and the reasoner; the window only its settings.
      inputs.params = config::readStageParams(configFrom(parser));
    } else {
      inputs = loadCommonInputs(parser);
    }
    double speed = inputs.params.replay.speed;
    if (parser.isSet("speed")) {
      bool ok = false;
      speed = parser.value("speed").toDouble(&ok);
      if (!ok || speed < 0.0) {
        std::fprintf(stderr, "anchorlab: --speed: expected a number ≥ 0\n");
        return 2;
      }
    }
    ui::registerSnapshotMetaType();
    // Loaded once here, so a broken model is one message before any window opens; each run
    // then gets its own on the worker thread.
    const bool reasoning = !monitor && reasonerFrom(parser, inputs.params.reasoning) != nullptr;
    const std::unique_ptr<ui::ReplayController> controller =
        monitor ? std::make_unique<ui::ReplayController>(monitorLink(parser, ns.toStdString()))
                : std::make_unique<ui::ReplayController>(
                      std::move(inputs.source), inputs.params.anchoring, inputs.matcher, speed);
    if (reasoning) {
      const config::ReasoningParams reasoning_params = inputs.params.reasoning;
      controller->setReasonerFactory(
          [&parser, reasoning_params] { return reasonerFrom(parser, reasoning_params); });
    }
    double screenshot_after_s = std::numeric_limits<double>::infinity();
    if (parser.isSet("after")) {
      bool ok = false;
      screenshot_after_s = parser.value("after").toDouble(&ok);
      if (!ok || screenshot_after_s < 0.0 || !parser.isSet("screenshot")) {
        std::fprintf(stderr, "anchorlab: --after: expected seconds ≥ 0, with --screenshot\n");
        return 2;
      }
    }
    if (parser.isSet("export-anchors") && !parser.isSet("screenshot")) {
      std::fprintf(stderr, "anchorlab: --export-anchors goes with --screenshot\n");
      return 2;
    }
    ui::MainWindow window(controller.get());
    window.setTrainingParams(inputs.params.training);
    window.setSourceFactory(
        sourceFactory(inputs.params, perceptionChoice(parser), inputs.seed, &parser),
        shippedScenarioNames());
    if (!parser.isSet("screenshot")) {
      // Screenshots show the default layout, whatever the user arranged last time.
      window.restoreSettings();
    }
    if (parser.isSet("query")) {
      window.askQuery(parser.value("query"));
    }
    if (parser.isSet("stats")) {
      window.writeStatsTo(parser.value("stats"));
    }
    if (parser.isSet("labels")) {
      window.openLabelStore(parser.value("labels"),
                            parser.isSet("annotator") ? parser.value("annotator")
                                                      : qEnvironmentVariable("USER", "anonymous"));
    }
    int exit_code = 0;
    if (parser.isSet("screenshot")) {
      window.scheduleScreenshot(parser.value("screenshot"), screenshot_after_s);
      const QString anchors_path = parser.value("export-anchors");
      QObject::connect(
          &window, &ui::MainWindow::screenshotTaken, &application,
          [&exit_code, &window, anchors_path](const QString& path, bool ok) {
            if (ok) {
              std::printf("anchorlab: saved the window to %s\n", qPrintable(path));
            } else {
              std::fprintf(stderr, "anchorlab: could not write %s\n", qPrintable(path));
              exit_code = 1;
            }
            if (!anchors_path.isEmpty()) {
              if (window.exportAnchors(anchors_path)) {
                std::printf("anchorlab: saved the anchors to %s\n", qPrintable(anchors_path));
              } else {
                std::fprintf(stderr, "anchorlab: %s\n", qPrintable(window.errorText()));
                exit_code = 1;
              }
            }
            QCoreApplication::quit();
          });
    }
    if (parser.isSet("exit-at-end")) {
      // Queued, so the window takes in the last snapshot before the event loop ends.
      QObject::connect(controller.get(), &ui::ReplayController::finished, &application,
                       &QCoreApplication::quit, Qt::QueuedConnection);
    }
    window.show();
    controller->play();
    const int loop_code = application.exec();
    if (node) {
      stopWindowNode(*node);
    }
    return exit_code != 0 ? exit_code : loop_code;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "anchorlab: %s\n", e.what());
    return 1;
  }
}

}  // namespace anchorlab::app
