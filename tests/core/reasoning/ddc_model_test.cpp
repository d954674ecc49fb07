#include <filesystem>

#include <gtest/gtest.h>

#include <anchorlab/reasoning/prolog_engine.hpp>

#include "prolog_test_support.hpp"

namespace anchorlab::reasoning {
namespace {

namespace fs = std::filesystem;

// The problems ddc_load_model/3 reports for `path`, as Prolog list text.
std::string problemsOf(const std::string& path, const std::string& model) {
  const std::vector<Bindings> rows = PrologEngine::instance().solutions(
      "ddc_model:ddc_load_model('" + path + "', " + model + ", P)");
  EXPECT_EQ(rows.size(), 1u);
  return rows.empty() ? "" : rows[0].at(0).second;
}

std::size_t count(const std::string& goal) {
  return PrologEngine::instance().solutions(goal).size();
}

TEST(DdcModelTest, ReadsEveryKindOfClauseOfTheDcpfLanguage) {
  const std::string path = test::writeTempFile("kinds.pl", R"(:- use_module('../dcpf.pl').
builtin(close_to(_, _)).
close_to(A, B) :- abs(A - B) < 0.1.
container(cup_a).
colour(X) ~ finite([0.5:red, 0.5:blue]) := container(X).
size(X) ~ gaussian(0.09, 0.0001).
empty(X) := container(X), \+ under(_, X):t ~= true.
pos(O):t+1 ~ gaussian(M, [0.01, 0, 0, 0.01]) <- pos(O):t ~= M.
pos(O):t+1 ~ indepGaussians([([0], [0.01]), ([0], [0.01])]) := \+ pos(O):t ~= _.
under(B, C):t+1 <- under(B, C):t ~= true, findall_forward(X, container(X), L), L \= [].
)");
  EXPECT_EQ(problemsOf(path, "kinds"), "[]");
  EXPECT_EQ(count("ddc_model:ddc_clause(kinds, transition, _, _, _, _)"), 2u);
  EXPECT_EQ(count("ddc_model:ddc_clause(kinds, transition_det, under(_, _), none, _, _)"), 1u);
  EXPECT_EQ(count("ddc_model:ddc_clause(kinds, static, _, _, _, _)"), 2u);
  EXPECT_EQ(count("ddc_model:ddc_clause(kinds, static_det, empty(_), none, _, _)"), 1u);
  EXPECT_EQ(count("ddc_model:ddc_builtin(kinds, close_to(_, _))"), 1u);
  // Plain Prolog goes into the model's own module and runs there.
  EXPECT_EQ(count("kinds:close_to(0.5, 0.55)"), 1u);
  EXPECT_EQ(count("kinds:container(cup_a)"), 1u);
  // Each clause knows its line.
  const std::vector<Bindings> where = PrologEngine::instance().solutions(
      "ddc_model:ddc_clause(kinds, static_det, _, _, _, _:Line)");
  ASSERT_EQ(where.size(), 1u);
  EXPECT_EQ(where[0].at(0).second, "7");
  fs::remove(path);
}

TEST(DdcModelTest, ErrorsNameTheFileAndLineAndTheRestStillLoads) {
  const std::string path = test::writeTempFile("errors.pl", R"(pos(O):t+1 ~ weird(3) <- true.
broken(:- .
fine ~ val(1).
late(X):t ~ val(1) <- true.
)");
  const std::string problems = problemsOf(path, "errors");
  EXPECT_NE(problems.find(path + ":1: unknown distribution weird/1"), std::string::npos)
      << problems;
  EXPECT_NE(problems.find(path + ":2:"), std::string::npos) << problems;
  EXPECT_NE(problems.find("Syntax error"), std::string::npos) << problems;
  EXPECT_NE(problems.find(path + ":4: a dynamic clause defines its head at t+1"), std::string::npos)
      << problems;
  EXPECT_EQ(count("ddc_model:ddc_clause(errors, static, fine, val(1), _, _)"), 1u);
  fs::remove(path);
}

TEST(DdcModelTest, TheHeaderOfADcpfProgramIsReadAndSkipped) {
  const std::string path = test::writeTempFile("header.pl", R"(:- use_module('../DC/dcpf.pl').
:- use_module('../DC/random/sampling.pl').
:- use_module(library(lists)).
:- set_options(default), set_query_propagation(true).
:- set_debug(false).
:- set_inference(backward(lazy)).
:- initialization(init).
coin ~ finite([0.2:true, 0.8:false]).
)");
  EXPECT_EQ(problemsOf(path, "header"), "[]");
  EXPECT_EQ(count("ddc_model:ddc_clause(header, static, coin, _, _, _)"), 1u);
  fs::remove(path);
  // Any other directive would run arbitrary code at load: refused, naming it.
  const std::string other = test::writeTempFile("directive.pl", ":- shell('true').\nc ~ val(1).\n");
  const std::string problems = problemsOf(other, "directive");
  EXPECT_NE(problems.find(other + ":1: the directive shell(true) is not run"), std::string::npos)
      << problems;
  EXPECT_EQ(count("ddc_model:ddc_clause(directive, static, c, _, _, _)"), 1u);
  fs::remove(other);
}

TEST(DdcModelTest, AMissingFileIsOneProblemAndReloadingReplacesTheModel) {
  EXPECT_NE(
      problemsOf("/no/such/model.pl", "missing").find("/no/such/model.pl: no such model file"),
      std::string::npos);
  const std::string first = test::writeTempFile("first.pl", "a ~ val(1).\nb ~ val(2).\n");
  const std::string second = test::writeTempFile("second.pl", "c ~ val(3).\n");
  EXPECT_EQ(problemsOf(first, "reloaded"), "[]");
  EXPECT_EQ(count("ddc_model:ddc_clause(reloaded, _, _, _, _, _)"), 2u);
  EXPECT_EQ(problemsOf(second, "reloaded"), "[]");
  EXPECT_EQ(count("ddc_model:ddc_clause(reloaded, _, _, _, _, _)"), 1u);
  fs::remove(first);
  fs::remove(second);
}

}  // namespace
}  // namespace anchorlab::reasoning
