// What the experiment programs (walk, push, motion experiments) print: each
// line to stdout as it is measured, and collected for the README block that
// --readme rewrites between <!-- NAME:begin --> and <!-- NAME:end -->; and
// the summary statistics of their tables.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace legkit::sim {

struct Report {
  std::ostringstream md;  ///< the README block's text so far
  /// Print `s` (flushed, so a long run shows progress) and keep it for the block.
  void line(const std::string& s = "");
};

/// Replace the text between `<!-- name:begin -->` and `<!-- name:end -->` in
/// `file` by `text`. False (with a message on stderr) if the file cannot be
/// read or written or has no such block; the file is then left as it was.
bool replace_block(const std::string& file, const std::string& text, const std::string& name);

/// Samples of one table cell; every statistic of no samples is 0.
struct Stats {
  std::vector<double> v;
  void add(double x) { v.push_back(x); }
  [[nodiscard]] double mean() const;
  [[nodiscard]] double min() const;
  [[nodiscard]] double max() const;
  [[nodiscard]] double median() const;  ///< the upper median of an even count
  [[nodiscard]] double mean_abs() const;
  [[nodiscard]] double max_abs() const;
};

}  // namespace legkit::sim
