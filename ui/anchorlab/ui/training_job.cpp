#include <exception>
#include <filesystem>
#include <utility>

#include <QMetaObject>

#include <anchorlab/common/error.hpp>
#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/ui/training_job.hpp>

namespace anchorlab::ui {
namespace {

// Progress for runTraining on the worker: reports become queued progressed() signals of the job,
// and cancel is the job's flag.
class QueuedProgress : public Progress {
 public:
  QueuedProgress(TrainingJob* job, const std::atomic<bool>& cancel) : job_(job), cancel_(cancel) {}

  void report(double fraction, const char* step) override {
    TrainingJob* job = job_;
    const QString text = QString::fromUtf8(step);
    QMetaObject::invokeMethod(
        job, [job, fraction, text] { emit job->progressed(fraction, text); }, Qt::QueuedConnection);
  }
  bool cancelled() const override { return cancel_.load(); }

 private:
  TrainingJob* job_;
  const std::atomic<bool>& cancel_;
};

}  // namespace

TrainingJob::TrainingJob(QObject* parent) : QObject(parent) {}

TrainingJob::~TrainingJob() {
  cancel_requested_ = true;
  if (worker_.joinable()) {
    worker_.join();
  }
}

bool TrainingJob::start(std::vector<std::string> store_paths, learning::TrainingPlan plan) {
  if (running_) {
    return false;
  }
  if (worker_.joinable()) {
    worker_.join();
  }
  cancel_requested_ = false;
  running_ = true;
  worker_ = std::thread(&TrainingJob::run, this, std::move(store_paths), std::move(plan));
  return true;
}

void TrainingJob::cancel() {
  if (running_) {
    cancel_requested_ = true;
  }
}

void TrainingJob::run(std::vector<std::string> store_paths, learning::TrainingPlan plan) {
  Outcome outcome = Outcome::kFinished;
  std::vector<learning::TrainingResult> results;
  std::string sources;
  QString message;
  try {
    std::vector<learning::LabelledPair> pairs;
    for (const std::string& path : store_paths) {
      // LabelStore::open creates a missing store and sets up an empty file as a new one; a
      // training run must never write a store.
      if (!std::filesystem::is_regular_file(path)) {
        throw InputError(path + ": no such label store");
      }
      if (std::filesystem::file_size(path) == 0) {
        throw InputError(path + ": empty file, not a label store");
      }
      const std::vector<learning::LabelledPair> more = learning::LabelStore::open(path).pairs();
      pairs.insert(pairs.end(), more.begin(), more.end());
      sources += (sources.empty() ? "" : ", ") + path;
    }
    if (pairs.empty()) {
      throw InputError((sources.empty() ? std::string("no label store") : sources) +
                       ": no labelled pairs");
    }
    QueuedProgress progress(this, cancel_requested_);
    results = learning::runTraining(pairs, plan, &progress);
    for (learning::TrainingResult& result : results) {
      result.matcher->setSource("trained on " + sources + " (" + result.training_note + ")");
    }
  } catch (const Cancelled&) {
    outcome = Outcome::kCancelled;
  } catch (const std::exception& e) {
    outcome = Outcome::kFailed;
    message = QString::fromUtf8(e.what());
  }
  QMetaObject::invokeMethod(
      this,
      [this, outcome, results = std::move(results), sources, message]() mutable {
        complete(outcome, std::move(results), sources, message);
      },
      Qt::QueuedConnection);
}

void TrainingJob::complete(Outcome outcome, std::vector<learning::TrainingResult> results,
                           const std::string& sources, const QString& message) {
  // The queued call is the worker's last act, so this join returns at once.
  worker_.join();
  running_ = false;
  switch (outcome) {
    case Outcome::kFinished:
      results_ = std::move(results);
      sources_ = sources;
      emit finished();
      break;
    case Outcome::kFailed:
      emit failed(message);
      break;
    case Outcome::kCancelled:
      emit cancelled();
      break;
  }
}

}  // namespace anchorlab::ui
