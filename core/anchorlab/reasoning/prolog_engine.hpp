#pragma once

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace anchorlab::reasoning {

/// One solution of a goal: each named variable the solution binds, with its value written as
/// Prolog text (quoted, e.g. `'cup-2'`), in the order the variables appear in the goal.
/// Variables left unbound and those named `_Like` this are left out.
using Bindings = std::vector<std::pair<std::string, std::string>>;

/// The process's embedded SWI-Prolog (Debian's libswipl), the runtime of the DDC reasoner, with
/// anchorlab's Prolog compiled in: the bootstrap predicates and the DDC model reader
/// (`ddc_model:ddc_load_model/3`).
/// SWI-Prolog runs one runtime per process, so this is a process-wide object, started on first
/// use. Calls from several threads are serialised; a thread gets its own Prolog engine on its
/// first call.
class PrologEngine {
 public:
  /// The engine, started on the first call. Throws std::runtime_error when SWI-Prolog cannot
  /// start (its home directory missing, say).
  static PrologEngine& instance();

  /// Loads (or reloads) the Prolog file at `path`. Throws InputError naming every problem as
  /// SWI-Prolog words it, e.g. "model.pl:12:8: Syntax error: Operator expected", joined by
  /// "; " — a file that does not exist, a syntax error, an error raised while loading.
  void consult(const std::string& path);

  /// Up to `limit` solutions of `goal` (Prolog text, e.g. "under(block, C)"). Throws
  /// std::runtime_error with SWI-Prolog's message for a goal that does not parse or raises.
  std::vector<Bindings> solutions(const std::string& goal, std::size_t limit = 1000);

  /// The flat list of numbers that the first solution of `goal` binds to its variable
  /// `variable`, as doubles (NaN where Prolog has nan). Throws std::runtime_error when the goal
  /// does not parse, raises, fails, or binds something else. Reads the list without writing it
  /// as text: the coupling reads every particle's positions this way each frame.
  std::vector<double> numbers(const std::string& goal, const std::string& variable);

  /// Where this thread's stack of SWI-Prolog's temporary text ("stacked strings") stands. Every
  /// call above leaves it where it found it; a process whose calls left text behind was
  /// aborted by SWI-Prolog after enough of them (found by the fuzzer).
  std::uintptr_t stackedStringsMark();

  PrologEngine(const PrologEngine&) = delete;
  PrologEngine& operator=(const PrologEngine&) = delete;

 private:
  PrologEngine();
  void attachThread();

  std::mutex mutex_;
};

}  // namespace anchorlab::reasoning
