#pragma once
/// Reading reference segmentations in the Princeton Segmentation Benchmark layout:
/// `GT/<id>/<id>_<k>.seg` (the benchmark's gt_all: every human segmentation of mesh <id>) or
/// `GT/<id>.seg` (a single reference), one segment id per line, line i = face i.
#include <filesystem>
#include <string>
#include <vector>

namespace partsynth {

/// Read one .seg file: one integer per line (surrounding blanks allowed, blank lines only at
/// the end). @param expected_faces  -1 to skip the count check.
/// @throws InputError(path, "line N", problem) on a bad line, InputError(path, "", "has N
/// segment ids but the mesh has M faces") on a count mismatch, InputError(path, "", "cannot
/// open file") when unreadable.
std::vector<int> read_segment_ids(const std::filesystem::path& path, int expected_faces);

/// Every reference segmentation of shape `id` under `gt_folder`: the files <id>_<k>.seg of the
/// folder gt_folder/<id>/ in increasing k (other names ignored), else the single file
/// gt_folder/<id>.seg, else none (empty result).
/// @throws InputError as read_segment_ids.
std::vector<std::vector<int>> read_psb_segmentations(const std::filesystem::path& gt_folder,
                                                     const std::string& id, int expected_faces);

/// The benchmark category of a PSB mesh number (1-20 Human, 21-40 Cup, … 381-400 FourLeg, the
/// 19 categories of Chen et al. 2009 plus 261-280 Spring), or "" for any other name.
std::string psb_category(const std::string& shape_name);

}  // namespace partsynth
