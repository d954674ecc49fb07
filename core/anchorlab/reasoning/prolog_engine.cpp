#include <stdexcept>

#include <SWI-Prolog.h>

#include <anchorlab/common/error.hpp>
#include <anchorlab/reasoning/builtin_models.hpp>
#include <anchorlab/reasoning/ddc_foreign.hpp>
#include <anchorlab/reasoning/prolog_engine.hpp>

namespace anchorlab::reasoning {
namespace detail {
extern const char kPrologBootstrapText[];
extern const char kDdcModelText[];
extern const char kDdcDistributionsText[];
extern const char kDdcCompileText[];
extern const char kDdcParticleText[];
extern const char kDdcFilterText[];
}  // namespace detail

namespace {

// Releases, at the end of a call from C, the temporary text SWI-Prolog stacked during it (read
// errors, messages, text conversions: its "stacked strings"). Prolog releases them when a
// foreign predicate returns, and a call from C is none: without this every model load left five
// to seven behind, and after some 190 000 loads the fuzzer saw SWI-Prolog abort the process with
// "Too many stacked strings".
class StackedStringsScope {
 public:
  StackedStringsScope() { PL_mark_string_buffers(&mark_); }
  ~StackedStringsScope() { PL_release_string_buffers_from_mark(mark_); }
  StackedStringsScope(const StackedStringsScope&) = delete;
  StackedStringsScope& operator=(const StackedStringsScope&) = delete;

 private:
  buf_mark_t mark_ = 0;
};

// Text of a Prolog string or atom term.
std::string textOf(term_t term) {
  char* chars = nullptr;
  if (!PL_get_chars(term, &chars, CVT_ATOM | CVT_STRING | REP_UTF8 | BUF_DISCARDABLE)) {
    throw std::runtime_error("embedded Prolog: a result is not text");
  }
  return chars;
}

// Loads the module `name` from `text` (Prolog source compiled into the binary).
bool loadModuleText(const std::string& name, const char* text) {
  const StackedStringsScope strings;
  const std::string goal_text =
      "T-(open_string(T, S), load_files(" + name + ", [stream(S)]), close(S))";
  const std::string source = text;
  const fid_t frame = PL_open_foreign_frame();
  const term_t pair = PL_new_term_ref();
  const term_t var = PL_new_term_ref();
  const term_t goal = PL_new_term_ref();
  const bool ok = PL_chars_to_term(goal_text.c_str(), pair) && PL_get_arg(1, pair, var) &&
                  PL_get_arg(2, pair, goal) &&
                  PL_unify_chars(var, PL_STRING | REP_UTF8, source.size(), source.c_str()) &&
                  PL_call(goal, nullptr);
  PL_discard_foreign_frame(frame);
  return ok;
}

// Makes `model`'s text readable as ddc_model:ddc_builtin_model(Name, Text).
bool registerBuiltinModel(const BuiltinModel& model) {
  const StackedStringsScope strings;
  const std::string text = model.text;
  const fid_t frame = PL_open_foreign_frame();
  const term_t triple = PL_new_term_ref();
  const term_t name = PL_new_term_ref();
  const term_t body = PL_new_term_ref();
  const term_t goal = PL_new_term_ref();
  const term_t rest = PL_new_term_ref();
  const bool ok = PL_chars_to_term("N-T-assertz(ddc_model:ddc_builtin_model(N, T))", triple) &&
                  PL_get_arg(1, triple, rest) && PL_get_arg(2, triple, goal) &&
                  PL_get_arg(1, rest, name) && PL_get_arg(2, rest, body) &&
                  PL_unify_chars(name, PL_ATOM | REP_UTF8, model.name.size(), model.name.c_str()) &&
                  PL_unify_chars(body, PL_STRING | REP_UTF8, text.size(), text.c_str()) &&
                  PL_call(goal, nullptr);
  PL_discard_foreign_frame(frame);
  return ok;
}

}  // namespace

PrologEngine& PrologEngine::instance() {
  static PrologEngine engine;
  return engine;
}

PrologEngine::PrologEngine() {
  // Quiet, no signal handlers of its own (the host owns SIGINT), no terminal, no user packs
  // or init file: the embedded runtime must behave the same on every machine.
  static char arg0[] = "anchorlab", arg1[] = "-q", arg2[] = "--no-signals", arg3[] = "--no-tty",
              arg4[] = "--no-packs", arg5[] = "-f", arg6[] = "none";
  static char* argv[] = {arg0, arg1, arg2, arg3, arg4, arg5, arg6, nullptr};
  if (!PL_is_initialised(nullptr, nullptr) && !PL_initialise(7, argv)) {
    throw std::runtime_error(
        "embedded Prolog: SWI-Prolog did not start (is swi-prolog-core "
        "installed?)");
  }
  // Before ddc_distributions.pl loads: it uses the foreign predicates when they exist.
  registerDdcForeign();
  // In dependency order: the filter imports from the model reader and the distributions.
  const std::pair<const char*, const char*> modules[] = {
      {"anchorlab_bootstrap", detail::kPrologBootstrapText},
      {"ddc_model", detail::kDdcModelText},
      {"ddc_distributions", detail::kDdcDistributionsText},
      {"ddc_compile", detail::kDdcCompileText},
      {"ddc_particle", detail::kDdcParticleText},
      {"ddc_filter", detail::kDdcFilterText}};
  for (const auto& [name, text] : modules) {
    if (!loadModuleText(name, text)) {
      throw std::runtime_error(std::string("embedded Prolog: ") + name + " did not load");
    }
  }
  // The shipped DDC models, readable by name (ddc_model:ddc_builtin_model/2).
  for (const BuiltinModel& model : builtinModels()) {
    if (!registerBuiltinModel(model)) {
      throw std::runtime_error("embedded Prolog: " + model.name + " was not registered");
    }
  }
}

std::uintptr_t PrologEngine::stackedStringsMark() {
  const std::lock_guard<std::mutex> lock(mutex_);
  attachThread();
  buf_mark_t mark = 0;
  PL_mark_string_buffers(&mark);
  return mark;
}

void PrologEngine::attachThread() {
  if (PL_thread_self() == -1 && PL_thread_attach_engine(nullptr) < 0) {
    throw std::runtime_error("embedded Prolog: no engine for this thread");
  }
}

void PrologEngine::consult(const std::string& path) {
  const std::lock_guard<std::mutex> lock(mutex_);
  attachThread();
  const StackedStringsScope strings;
  const fid_t frame = PL_open_foreign_frame();
  const term_t args = PL_new_term_refs(2);
  static const predicate_t consult = PL_predicate("anchorlab_consult", 2, "anchorlab_bootstrap");
  std::string problems;
  if (!PL_unify_chars(args, PL_ATOM | REP_UTF8, path.size(), path.c_str()) ||
      !PL_call_predicate(nullptr, PL_Q_NODEBUG | PL_Q_CATCH_EXCEPTION, consult, args)) {
    problems = path + ": could not be loaded";
  } else {
    const term_t tail = PL_copy_term_ref(args + 1);
    const term_t head = PL_new_term_ref();
    while (PL_get_list(tail, head, tail)) {
      problems += (problems.empty() ? "" : "; ") + textOf(head);
    }
  }
  PL_discard_foreign_frame(frame);
  if (!problems.empty()) {
    throw InputError(problems);
  }
}

std::vector<Bindings> PrologEngine::solutions(const std::string& goal, std::size_t limit) {
  const std::lock_guard<std::mutex> lock(mutex_);
  attachThread();
  const StackedStringsScope strings;
  const fid_t frame = PL_open_foreign_frame();
  const term_t args = PL_new_term_refs(4);
  static const predicate_t solve = PL_predicate("anchorlab_solutions", 4, "anchorlab_bootstrap");
  std::vector<Bindings> rows;
  std::string error;
  if (!PL_unify_chars(args, PL_STRING | REP_UTF8, goal.size(), goal.c_str()) ||
      !PL_unify_int64(args + 1, static_cast<int64_t>(limit)) ||
      !PL_call_predicate(nullptr, PL_Q_NODEBUG | PL_Q_CATCH_EXCEPTION, solve, args)) {
    error = "the query could not be run";
  } else {
    error = textOf(args + 3);
    const term_t row_tail = PL_copy_term_ref(args + 2);
    const term_t row = PL_new_term_ref();
    const term_t pair_tail = PL_new_term_ref();
    const term_t pair = PL_new_term_ref();
    const term_t part = PL_new_term_ref();
    while (PL_get_list(row_tail, row, row_tail)) {
      Bindings bindings;
      if (!PL_put_term(pair_tail, row)) {
        break;
      }
      while (PL_get_list(pair_tail, pair, pair_tail)) {
        std::string name, value;
        if (PL_get_arg(1, pair, part)) {
          name = textOf(part);
        }
        if (PL_get_arg(2, pair, part)) {
          value = textOf(part);
        }
        bindings.emplace_back(std::move(name), std::move(value));
      }
      rows.push_back(std::move(bindings));
    }
  }
  PL_discard_foreign_frame(frame);
  if (!error.empty()) {
    throw std::runtime_error(goal + ": " + error);
  }
  return rows;
}

std::vector<double> PrologEngine::numbers(const std::string& goal, const std::string& variable) {
  const std::lock_guard<std::mutex> lock(mutex_);
  attachThread();
  const StackedStringsScope strings;
  const fid_t frame = PL_open_foreign_frame();
  const term_t args = PL_new_term_refs(4);
  static const predicate_t read = PL_predicate("anchorlab_numbers", 4, "anchorlab_bootstrap");
  std::vector<double> values;
  std::string error;
  if (!PL_unify_chars(args, PL_STRING | REP_UTF8, goal.size(), goal.c_str()) ||
      !PL_unify_chars(args + 1, PL_ATOM | REP_UTF8, variable.size(), variable.c_str()) ||
      !PL_call_predicate(nullptr, PL_Q_NODEBUG | PL_Q_CATCH_EXCEPTION, read, args)) {
    error = "the query could not be run";
  } else {
    error = textOf(args + 3);
    const term_t tail = PL_copy_term_ref(args + 2);
    const term_t head = PL_new_term_ref();
    double value = 0.0;
    while (PL_get_list(tail, head, tail) && PL_get_float(head, &value)) {
      values.push_back(value);
    }
  }
  PL_discard_foreign_frame(frame);
  if (!error.empty()) {
    throw std::runtime_error(goal + ": " + error);
  }
  return values;
}

}  // namespace anchorlab::reasoning
