// The --weights option of `features` and `coanalyze` (apps/partsynth/weights_option.cpp): laid
// over the defaults, and a UsageError naming --weights for every malformed item.
#include "partsynth/weights_option.h"

#include <gtest/gtest.h>

#include "partsynth/core/error.h"

using partsynth::cli::feature_name_list;
using partsynth::cli::parse_weights_option;

TEST(WeightsOption, GivenWeightsReplaceTheDefaultsOneByOne) {
  const std::map<std::string, double> defaults{{"gc", 0}, {"cf", 0}, {"agd", 1}};
  const auto w = parse_weights_option("agd=0.5,sdf=2,,gc=1", defaults);
  EXPECT_EQ(w, (std::map<std::string, double>{{"agd", 0.5}, {"sdf", 2}, {"gc", 1}, {"cf", 0}}));
  EXPECT_EQ(parse_weights_option("", defaults), defaults);
  EXPECT_EQ(parse_weights_option("normal=0"), (std::map<std::string, double>{{"normal", 0}}));
}

TEST(WeightsOption, MalformedItemsNameTheOptionAndTheProblem) {
  const std::pair<const char*, const char*> cases[] = {
      {"agd", "expected NAME=VALUE"},   {"curvature=1", "unknown feature 'curvature'"},
      {"agd=x", "'x' is not a number"}, {"agd=-1", "agd must be >= 0"},
      {"sdf=inf", "sdf must be >= 0"},  {"sdf=nan", "sdf must be >= 0"},
  };
  for (const auto& [text, problem] : cases) {
    try {
      parse_weights_option(text);
      ADD_FAILURE() << "'" << text << "' was accepted";
    } catch (const partsynth::UsageError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind("--weights: ", 0), 0u) << m;
      EXPECT_NE(m.find(problem), std::string::npos) << m;
    }
  }
}

TEST(WeightsOption, TheNameListIsEveryFeature) {
  EXPECT_EQ(feature_name_list(), "agd, gc, cf, sdf, sc, normal, base");
}
