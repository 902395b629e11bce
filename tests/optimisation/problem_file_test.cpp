// Problem files as a class of input: nothing is silently ignored (a misspelt field, a key given
// twice, a name given twice, an exponent of another cost), a byte-order mark changes nothing,
// and any value at an extreme magnitude is refused or solved into finite numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "sinew/error.hpp"
#include "sinew/optimisation/activation_solver.hpp"
#include "sinew/optimisation/feasible_range.hpp"
#include "sinew/optimisation/problem_file.hpp"

namespace sinew {
namespace {

const char* const kFields[] = {"muscles", "axes", "torque_per_activation", "torques", "max_force", "pcsa", "weights", "cost"};

// A random feasible-looking problem with every optional field, one field per line.
std::string random_problem(std::mt19937& rng, int axes, int muscles, const std::string& cost = "stress") {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::ostringstream s;
  s.precision(17);
  auto list = [&](const char* prefix, int count, auto value) {
    s << "[";
    for (int i = 0; i < count; ++i) s << (i ? ", " : "") << prefix << value(i);
    s << "]";
  };
  s << "muscles: ";
  list("m", muscles, [](int i) { return i; });
  s << "\naxes: ";
  list("x", axes, [](int i) { return i; });
  s << "\ntorque_per_activation:\n";
  for (int j = 0; j < axes; ++j) {
    s << "  - ";
    list("", muscles, [&](int) { return 20 * u(rng); });
    s << "\n";
  }
  s << "torques: ";
  list("", axes, [&](int) { return 2 * u(rng); });
  s << "\nmax_force: ";
  list("", muscles, [&](int) { return 500 + 400 * u(rng); });
  s << "\npcsa: ";
  list("", muscles, [&](int) { return 5 + 4 * u(rng); });
  s << "\nweights: ";
  list("", muscles, [&](int) { return 1.5 + u(rng); });
  s << "\ncost: " << cost << "\n";
  return s.str();
}

std::string refusal(const std::string& text) {
  try {
    load_problem_text(text, "p.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ProblemFile, MisspeltFieldsAreRefusedWithTheNearName) {
  std::mt19937 rng(3);
  for (const char* field : kFields) {
    for (int trial = 0; trial < 4; ++trial) {
      std::string typo = field;
      const size_t at = 1 + rng() % (typo.size() - 1);
      if (trial % 2) std::swap(typo[at - 1], typo[at]);  // weigths
      else typo.erase(at, 1);                            // weigts
      if (typo == field) continue;
      std::string text = random_problem(rng, 2, 3);
      const auto line = text.find(std::string(field) + ":");
      text.replace(line, std::string(field).size(), typo);
      const std::string message = refusal(text);
      EXPECT_NE(message.find("field '" + typo + "': unknown field"), std::string::npos) << message;
      const std::string quoted = std::string("'").append(field).append("'");  // (GCC 12 -Wrestrict on "'" + ...)
      EXPECT_NE(message.find(quoted), std::string::npos) << message;
    }
  }
}

TEST(ProblemFile, FieldsGivenTwiceAreRefused) {
  std::mt19937 rng(4);
  for (const char* field : kFields) {
    std::string text = random_problem(rng, 2, 3);
    const auto start = text.find(std::string(field) + ":");
    const auto end = std::string(field) == "torque_per_activation" ? text.find("torques:") : text.find('\n', start) + 1;
    text += text.substr(start, end - start);
    const std::string message = refusal(text);
    EXPECT_NE(message.find("field '" + std::string(field) + "': key given twice"), std::string::npos) << message;
  }
}

TEST(ProblemFile, NamesGivenTwiceAreRefused) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const int axes = 2 + static_cast<int>(rng() % 3), muscles = 2 + static_cast<int>(rng() % 5);
    const bool in_axes = trial % 2;
    const int count = in_axes ? axes : muscles;
    const int a = static_cast<int>(rng() % count), b = (a + 1 + static_cast<int>(rng() % (count - 1))) % count;
    std::string text = random_problem(rng, axes, muscles);
    const std::string prefix = in_axes ? "x" : "m";
    const auto list = text.find(in_axes ? "axes:" : "muscles:");
    // Rename entry b as entry a.
    const auto at = text.find((b ? ", " : "[") + prefix + std::to_string(b) + (b == count - 1 ? "]" : ","), list);
    text.replace(at + (b ? 2 : 1), (prefix + std::to_string(b)).size(), prefix + std::to_string(a));
    const std::string message = refusal(text);
    EXPECT_NE(message.find("appears twice"), std::string::npos) << message << "\n" << text;
    EXPECT_NE(message.find(in_axes ? "axes[" : "muscles["), std::string::npos) << message;
  }
}

TEST(ProblemFile, AnExponentOfAnotherCostIsRefused) {
  std::mt19937 rng(6);
  EXPECT_NE(refusal(random_problem(rng, 1, 2, "sum_squares") + "p: 3\n").find("field 'p': is the exponent of cost sum_power"),
            std::string::npos);
  EXPECT_NE(refusal(random_problem(rng, 1, 2, "sum_power\np: 3") + "n: 3\n").find("field 'n'"), std::string::npos);
  EXPECT_NE(refusal(random_problem(rng, 1, 2, "stress") + "p: 3\n").find("field 'p'"), std::string::npos);
  EXPECT_EQ(refusal(random_problem(rng, 1, 2, "stress") + "n: 2\n"), "");
}

TEST(ProblemFile, ByteOrderMarkChangesNothing) {
  std::mt19937 rng(8);
  const std::string text = random_problem(rng, 3, 5);
  const ProblemFile plain = load_problem_text(text, "p.yaml"), marked = load_problem_text("\xEF\xBB\xBF" + text, "p.yaml");
  EXPECT_EQ(plain.muscles, marked.muscles);
  EXPECT_EQ(plain.problem.torque_per_activation, marked.problem.torque_per_activation);
  EXPECT_EQ(plain.problem.weights, marked.problem.weights);
}

// Every number of random problems, replaced by an extreme magnitude: refused, or solved (and
// its feasible ranges computed) into finite numbers. Before the bounds, torque_per_activation
// entries of 1e308 were reported "optimal" with a residual of the whole request, and ranges
// "ok" with infinite limits.
TEST(ProblemFile, ExtremeValuesAreRefusedOrGiveFiniteResults) {
  std::mt19937 rng(9);
  const char* extremes[] = {"1e308", "-1e308", "1e300", "1e-300", "1e12", "-1e12", "1e-12", "4.9e-324", "1e200"};
  int refused = 0, solved = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int axes = 1 + static_cast<int>(rng() % 3), muscles = 2 + static_cast<int>(rng() % 6);
    const char* costs[] = {"stress", "sum_squares", "min_max", "sum_power\np: 7", "stress\nn: 60"};
    std::string text = random_problem(rng, axes, muscles, costs[trial % 5]);
    // Pick one number of the file (anything after a '[' , ',' or ': ' that starts a digit or '-').
    std::vector<size_t> numbers;
    for (size_t i = 1; i < text.size(); ++i)
      if ((std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '-') &&
          (text[i - 1] == ' ' || text[i - 1] == '[') && text.rfind('\n', i) + 1 != i &&
          (text[i - 2] == ',' || text[i - 1] == '[' || text[i - 2] == ':'))
        numbers.push_back(i);
    const size_t at = numbers[rng() % numbers.size()];
    const size_t end = text.find_first_of(",]\n", at);
    text.replace(at, end - at, extremes[rng() % std::size(extremes)]);
    ProblemFile file;
    try {
      file = load_problem_text(text, "p.yaml");
    } catch (const InputError& e) {
      ++refused;
      continue;
    }
    ++solved;
    ActivationSolver solver(axes, muscles);
    const ActivationSolution& s = solver.solve(file.problem);
    // (the stress cost at n = 60 may exceed a double; its log10 may not)
    EXPECT_TRUE(s.activations.allFinite() && s.torque_residual.allFinite() &&
                (std::isfinite(s.objective) || std::isfinite(s.objective_log10))) << text;
    FeasibleRanges ranges(axes, muscles);
    for (const AxisRange& r : ranges.compute(file.problem.torque_per_activation, file.problem.torques))
      EXPECT_TRUE(std::isfinite(r.min) && std::isfinite(r.max)) << text;
  }
  EXPECT_GT(refused, 100);
  EXPECT_GT(solved, 20);
}

}  // namespace
}  // namespace sinew
