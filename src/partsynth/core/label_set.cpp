#include "partsynth/core/label_set.h"

namespace partsynth {

std::optional<int> LabelSet::find(const std::string& name) const {
  for (int i = 0; i < size(); ++i)
    if (names[i] == name) return i;
  return std::nullopt;
}

int LabelSet::add(const std::string& name) {
  if (auto i = find(name)) return *i;
  names.push_back(name);
  colors.push_back(palette_color(size() - 1));
  return size() - 1;
}

Color palette_color(int i) {
  // Tableau 10, a qualitative palette that stays distinguishable on screen and in print.
  static const Color k_palette[] = {{0.306f, 0.475f, 0.655f}, {0.949f, 0.557f, 0.169f},
                                    {0.882f, 0.341f, 0.349f}, {0.463f, 0.718f, 0.698f},
                                    {0.349f, 0.631f, 0.310f}, {0.929f, 0.788f, 0.282f},
                                    {0.690f, 0.478f, 0.631f}, {1.000f, 0.616f, 0.655f},
                                    {0.612f, 0.459f, 0.373f}, {0.729f, 0.690f, 0.675f}};
  constexpr int n = sizeof(k_palette) / sizeof(k_palette[0]);
  if (i < 0) return {0.5f, 0.5f, 0.5f};
  return k_palette[i % n];
}

}  // namespace partsynth
