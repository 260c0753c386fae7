// Classification metrics and report printing shared by every ttr-eval task:
// per-class precision / recall / F1 / support, macro average, accuracy, a
// readable side-by-side table and the DESIGN.md section 4 JSON object.
#ifndef TTR_TOOLS_EVAL_METRICS_H_
#define TTR_TOOLS_EVAL_METRICS_H_

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "nlohmann/json.hpp"

namespace eval {

struct ClassMetrics {
  double precision = 0, recall = 0, f1 = 0;
  int support = 0;  // Gold count.
};

// Counts (gold, predicted) label pairs. Labels are free strings.
class ConfusionCounter {
 public:
  // `classes` fixes the order of the report; labels outside it are still counted.
  explicit ConfusionCounter(std::vector<std::string> classes = {}) : classes_(std::move(classes)) {}
  void Add(const std::string& gold, const std::string& predicted);
  // Per-class metrics for `classes` (or every label seen, sorted, when empty).
  std::map<std::string, ClassMetrics> PerClass() const;
  // Unweighted mean F1 over classes with support > 0 or predictions > 0.
  double MacroF1() const;
  double Accuracy() const;
  int total() const { return total_; }
  // Rows gold, columns predicted.
  void PrintConfusion(std::ostream& out, const std::string& title) const;
  std::vector<std::string> Classes() const;

 private:
  std::vector<std::string> classes_;
  std::map<std::pair<std::string, std::string>, int> counts_;
  int total_ = 0, correct_ = 0;
};

// One system's line in a report.
struct SystemReport {
  std::string name;
  std::map<std::string, ClassMetrics> per_class;
  double macro_f1 = 0;
  double accuracy = 0;
  std::map<std::string, double> extra;  // e.g. {"span_f1", 0.8}, {"choice_accuracy", ..}.
};

SystemReport ReportFrom(const std::string& name, const ConfusionCounter& counter);

// Per-class rows (precision, recall, F1, support) for every system side by side,
// then macro F1, accuracy and every extra figure.
void PrintTable(std::ostream& out, const std::string& task, const std::string& data, int items,
                const std::vector<SystemReport>& systems);

// {"task", "data", "items", "systems": [{"name", "macro_f1", "accuracy",
// "per_class": {...}, <extra>...}]}
nlohmann::json ToJson(const std::string& task, const std::string& data, int items,
                      const std::vector<SystemReport>& systems);

}  // namespace eval

#endif  // TTR_TOOLS_EVAL_METRICS_H_
