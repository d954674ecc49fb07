#pragma once

#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include <QObject>
#include <QString>

#include <anchorlab/learning/training_run.hpp>

namespace anchorlab::ui {

/// One training run in the background: reads the label stores and calls learning::runTraining
/// on a worker thread, and reports back on the thread that owns the job (the GUI thread) through
/// queued calls, so no slot connected to it ever runs on the worker. One run at a time.
class TrainingJob : public QObject {
  Q_OBJECT

 public:
  explicit TrainingJob(QObject* parent = nullptr);
  /// Cancels a running run and waits for the model being trained to finish.
  ~TrainingJob() override;

  /// Starts a run over the pairs of every store in `store_paths` (in order), measured and
  /// trained as `plan` says. False, and nothing started, while a run is going.
  bool start(std::vector<std::string> store_paths, learning::TrainingPlan plan);
  /// Asks the run to stop; it does between two models (fold models included) and then emits
  /// cancelled(). Does nothing when no run is going.
  void cancel();
  /// True from start() until one of finished(), failed() or cancelled() has been emitted.
  bool isRunning() const { return running_; }

  /// The results of the last finished run, in plan order; their models' source names the
  /// stores and what each model was trained on.
  const std::vector<learning::TrainingResult>& results() const { return results_; }
  /// The stores of the last finished run, comma-separated, for the models' sidecars.
  const std::string& sources() const { return sources_; }

 signals:
  /// Fraction of models done, in [0, 1], and the step under way ("svm, with_time: fold 2 of 5").
  void progressed(double fraction, const QString& step);
  /// The run is done and results() holds its results.
  void finished();
  /// The run stopped on an error: a store that does not open, or data it cannot train on.
  /// `message` is one line.
  void failed(const QString& message);
  /// The run stopped because cancel() was called; results() is unchanged.
  void cancelled();

 private:
  enum class Outcome { kFinished, kFailed, kCancelled };
  /// The worker's body; everything it hands back goes through a queued call.
  void run(std::vector<std::string> store_paths, learning::TrainingPlan plan);
  /// On the owning thread: joins the worker, keeps the results and emits the outcome's signal.
  void complete(Outcome outcome, std::vector<learning::TrainingResult> results,
                const std::string& sources, const QString& message);

  std::thread worker_;
  std::atomic<bool> cancel_requested_{false};
  bool running_ = false;
  std::vector<learning::TrainingResult> results_;
  std::string sources_;
};

}  // namespace anchorlab::ui
