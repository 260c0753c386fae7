#include "tools/eval/metrics.h"

#include <algorithm>
#include <cstdio>
#include <iomanip>
#include <set>

namespace eval {

void ConfusionCounter::Add(const std::string& gold, const std::string& predicted) {
  ++counts_[{gold, predicted}];
  ++total_;
  if (gold == predicted) ++correct_;
}

std::vector<std::string> ConfusionCounter::Classes() const {
  if (!classes_.empty()) return classes_;
  std::set<std::string> seen;
  for (const auto& [k, n] : counts_) {
    seen.insert(k.first);
    seen.insert(k.second);
  }
  return {seen.begin(), seen.end()};
}

std::map<std::string, ClassMetrics> ConfusionCounter::PerClass() const {
  std::map<std::string, ClassMetrics> out;
  for (const std::string& c : Classes()) {
    int tp = 0, gold = 0, pred = 0;
    for (const auto& [k, n] : counts_) {
      if (k.first == c) gold += n;
      if (k.second == c) pred += n;
      if (k.first == c && k.second == c) tp += n;
    }
    ClassMetrics m;
    m.support = gold;
    m.precision = pred > 0 ? static_cast<double>(tp) / pred : 0;
    m.recall = gold > 0 ? static_cast<double>(tp) / gold : 0;
    m.f1 = m.precision + m.recall > 0 ? 2 * m.precision * m.recall / (m.precision + m.recall) : 0;
    out[c] = m;
  }
  return out;
}

double ConfusionCounter::MacroF1() const {
  double sum = 0;
  int n = 0;
  for (const std::string& c : Classes()) {
    int gold = 0, pred = 0;
    for (const auto& [k, cnt] : counts_) {
      if (k.first == c) gold += cnt;
      if (k.second == c) pred += cnt;
    }
    if (gold == 0 && pred == 0) continue;
    sum += PerClass().at(c).f1;
    ++n;
  }
  return n > 0 ? sum / n : 0;
}

double ConfusionCounter::Accuracy() const {
  return total_ > 0 ? static_cast<double>(correct_) / total_ : 0;
}

void ConfusionCounter::PrintConfusion(std::ostream& out, const std::string& title) const {
  const std::vector<std::string> classes = Classes();
  out << "\n" << title << " (rows: gold, columns: predicted)\n" << std::setw(18) << "";
  for (const auto& c : classes) out << std::setw(9) << c.substr(0, 8);
  out << "\n";
  for (const auto& g : classes) {
    out << std::setw(18) << g.substr(0, 17);
    for (const auto& p : classes) {
      auto it = counts_.find({g, p});
      out << std::setw(9) << (it == counts_.end() ? 0 : it->second);
    }
    out << "\n";
  }
}

SystemReport ReportFrom(const std::string& name, const ConfusionCounter& counter) {
  SystemReport r;
  r.name = name;
  r.per_class = counter.PerClass();
  r.macro_f1 = counter.MacroF1();
  r.accuracy = counter.Accuracy();
  return r;
}

void PrintTable(std::ostream& out, const std::string& task, const std::string& data, int items,
                const std::vector<SystemReport>& systems) {
  out << "task: " << task << "   data: " << data << "   items: " << items << "\n\n";
  std::set<std::string> classes;
  for (const auto& s : systems)
    for (const auto& [c, m] : s.per_class) classes.insert(c);
  std::set<std::string> extras;
  for (const auto& s : systems)
    for (const auto& [k, v] : s.extra) extras.insert(k);
  size_t w = 18;  // The first column fits the longest class or figure name.
  for (const auto& names : {classes, extras})
    for (const auto& n : names) w = std::max(w, n.size() + 1);
  out << std::left << std::setw(w) << "class";
  for (const auto& s : systems) out << "| " << std::setw(26) << s.name;
  out << "\n" << std::setw(w) << "";
  for (size_t i = 0; i < systems.size(); ++i) out << "| " << std::setw(26) << "P     R     F1    n";
  out << "\n" << std::string(w + 28 * systems.size(), '-') << "\n";
  char buf[64];
  for (const auto& c : classes) {
    out << std::setw(w) << c;
    for (const auto& s : systems) {
      auto it = s.per_class.find(c);
      ClassMetrics m = it == s.per_class.end() ? ClassMetrics{} : it->second;
      std::snprintf(buf, sizeof(buf), "%.3f %.3f %.3f %-4d", m.precision, m.recall, m.f1,
                    m.support);
      out << "| " << std::setw(26) << buf;
    }
    out << "\n";
  }
  out << std::string(w + 28 * systems.size(), '-') << "\n";
  auto row = [&](const std::string& label, auto get) {
    out << std::setw(w) << label;
    for (const auto& s : systems) {
      std::snprintf(buf, sizeof(buf), "%.3f", get(s));
      out << "| " << std::setw(26) << buf;
    }
    out << "\n";
  };
  row("macro F1", [](const SystemReport& s) { return s.macro_f1; });
  row("accuracy", [](const SystemReport& s) { return s.accuracy; });
  for (const auto& k : extras) {
    row(k, [&](const SystemReport& s) {
      auto it = s.extra.find(k);
      return it == s.extra.end() ? 0.0 : it->second;
    });
  }
  out << std::right;
}

nlohmann::json ToJson(const std::string& task, const std::string& data, int items,
                      const std::vector<SystemReport>& systems) {
  nlohmann::json j = {{"task", task}, {"data", data}, {"items", items}};
  j["systems"] = nlohmann::json::array();
  for (const auto& s : systems) {
    nlohmann::json sj = {{"name", s.name}, {"macro_f1", s.macro_f1}, {"accuracy", s.accuracy}};
    sj["per_class"] = nlohmann::json::object();
    for (const auto& [c, m] : s.per_class) {
      sj["per_class"][c] = {{"precision", m.precision}, {"recall", m.recall}, {"f1", m.f1},
                            {"support", m.support}};
    }
    for (const auto& [k, v] : s.extra) sj[k] = v;
    j["systems"].push_back(sj);
  }
  return j;
}

}  // namespace eval
