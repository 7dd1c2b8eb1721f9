#pragma once
/// The --weights option shared by `features` and `coanalyze`: per-feature weights of the
/// co-analysis (thesis §4.2.1 feature selection, eq. 4.2 weights; 0 disables a feature).
#include <map>
#include <string>

namespace partsynth::cli {

/// The feature names for help texts: "agd, gc, cf, sdf, sc, normal, base" (feature_names()).
std::string feature_name_list();

/// "agd=1,sdf=0.5" → {agd: 1, sdf: 0.5}, laid over `defaults` (names not given keep their
/// default). Empty items are skipped.
/// @throws UsageError naming --weights for a missing '=', an unknown feature name (the list of
///         known names is given), a value that is not a number, or a negative / non-finite one.
std::map<std::string, double> parse_weights_option(const std::string& text,
                                                   std::map<std::string, double> defaults = {});

}  // namespace partsynth::cli
