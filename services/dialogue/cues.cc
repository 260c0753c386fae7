#include "services/dialogue/cues.h"

#include <cstdio>
#include <cstdlib>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "lexicon/lexicon.h"
#include "lexicon/tokenizer.h"

namespace dialogue {
namespace {

using lexicon::ListLines;

bool ParsePosition(absl::string_view name, Position* out) {
  static const auto* names = new std::map<std::string, Position, std::less<>>{
      {"left", Position::kLeft},       {"right", Position::kRight},
      {"middle", Position::kMiddle},   {"closest", Position::kClosest},
      {"farthest", Position::kFarthest}, {"top", Position::kTop},
      {"bottom", Position::kBottom},   {"big", Position::kBiggest},
      {"small", Position::kSmallest},  {"upright", Position::kUpright},
      {"lying", Position::kLying}};
  auto it = names->find(name);
  if (it == names->end()) return false;
  *out = it->second;
  return true;
}

Cue PhraseCue(const std::string& name) {
  if (name == "yes.txt") return Cue::kYes;
  if (name == "no.txt") return Cue::kNo;
  if (name == "any.txt") return Cue::kAny;
  if (name == "abort.txt") return Cue::kAbort;
  if (name == "unsure.txt") return Cue::kUnsure;
  return Cue::kNone;
}

}  // namespace

int CuePriority(Cue cue) {
  switch (cue) {
    case Cue::kAbort: return 5;
    case Cue::kAny: return 4;
    case Cue::kUnsure: return 3;
    case Cue::kNo: return 2;
    case Cue::kYes: return 1;
    case Cue::kNone: return 0;
  }
  return 0;
}

absl::Status CueLexicon::AddList(const std::string& name, const std::string& text) {
  const std::map<std::string, absl::flat_hash_set<std::string>*> sets = {
      {"fillers.txt", &fillers_},         {"glue.txt", &glue_},
      {"hedges.txt", &hedges_},           {"intensifiers.txt", &intensifiers_},
      {"known_words.txt", &known_},       {"short_words.txt", &short_words_},
      {"one_words.txt", &one_words_},     {"determiners.txt", &determiners_},
      {"clause_openers.txt", &clause_openers_}, {"question_openers.txt", &question_openers_},
      {"trailers.txt", &trailers_},       {"fetch_verbs.txt", &fetch_verbs_},       {"typo_targets.txt", nullptr},
      {"subjects.txt", &subjects_},       {"answer_verbs.txt", &answer_verbs_},
      {"clause_breaks.txt", &clause_breaks_}, {"verb_adverbs.txt", &verb_adverbs_},
      {"thanks.txt", &thanks_},           {"corrections.txt", &corrections_},
      {"request_verbs.txt", &request_verbs_}, {"easy_criteria.txt", &easy_criteria_}};
  const Cue cue = PhraseCue(name);
  for (const auto& [n, line] : ListLines(text)) {
    auto bad = [&, n = n](absl::string_view why) {
      return absl::InvalidArgumentError(absl::StrCat(name, ":", n, ": ", why));
    };
    if (cue != Cue::kNone) {
      CuePhrase phrase{lexicon::Tokenize(line), cue};
      if (phrase.words.empty()) return bad("empty phrase");
      // "nuh-uh" is also typed "nuh uh": the hyphenated words split, as a second phrase.
      CuePhrase split{{}, cue};
      for (const std::string& w : phrase.words) {
        for (absl::string_view part : absl::StrSplit(w, '-', absl::SkipEmpty())) {
          split.words.emplace_back(part);
        }
      }
      const bool hyphenated = split.words.size() != phrase.words.size();
      for (CuePhrase* p : {&phrase, &split}) {
        if (p == &split && !hyphenated) break;
        by_first_[p->words[0]].push_back(static_cast<int>(phrases_.size()));
        cue_words_.insert(p->words.begin(), p->words.end());
        phrases_.push_back(std::move(*p));
      }
      continue;
    }
    auto set = sets.find(name);
    if (set != sets.end()) {
      for (absl::string_view w : absl::StrSplit(line, ' ', absl::SkipEmpty())) {
        if (set->second == nullptr) {
          typo_targets_.emplace_back(w);
        } else {
          set->second->insert(std::string(w));
        }
      }
      continue;
    }
    std::vector<std::string> cols = absl::StrSplit(line, '\t', absl::SkipEmpty());
    if (cols.size() < 2) return bad("expected word<TAB>value");
    const std::string& word = cols[0];
    int index = 0;
    Position position;
    if (name == "ordinals.tsv" || name == "numbers.tsv") {
      if (!absl::SimpleAtoi(cols[1], &index)) return bad("index is not a number");
      (name == "ordinals.tsv" ? ordinals_ : numbers_)[word] = index;
    } else if (name == "positions.tsv" || name == "sizes.tsv") {
      if (!ParsePosition(cols[1], &position)) return bad("unknown position");
      (name == "positions.tsv" ? positions_ : sizes_)[word] = position;
    } else if (name == "relations.tsv") {
      RelationWord r;
      Relation rel;
      if (cols[1] != "-") {
        if (!ParseRelation(cols[1], &rel)) return bad("unknown relation");
        r.relation = rel;
      }
      r.needs_of = cols.size() > 2 && cols[2] == "of";
      if (cols.size() > 2 && cols[2] == "nearest") r.extreme = 1;
      if (cols.size() > 2 && cols[2] == "farthest") r.extreme = -1;
      if (cols.size() > 2 && !r.needs_of && r.extreme == 0) return bad("third column is not of / nearest / farthest");
      relations_[word] = r;
    } else {
      return bad("unknown list");
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<std::unique_ptr<CueLexicon>> CueLexicon::Parse(
    const std::map<std::string, std::string>& sources) {
  std::unique_ptr<CueLexicon> lex(new CueLexicon());
  for (const auto& [name, text] : sources) {
    absl::Status status = lex->AddList(name, text);
    if (!status.ok()) return status;
  }
  return lex;
}

const CueLexicon& CueLexicon::Get() {
  static const CueLexicon* lex = [] {
    absl::StatusOr<std::unique_ptr<CueLexicon>> parsed = Parse(BuiltinCueSources());
    if (!parsed.ok()) {
      std::fprintf(stderr, "data/dialogue/cues: %s\n", parsed.status().ToString().c_str());
      std::abort();
    }
    return parsed->release();
  }();
  return *lex;
}

const std::vector<int>* CueLexicon::PhrasesStartingWith(const std::string& word) const {
  auto it = by_first_.find(word);
  return it == by_first_.end() ? nullptr : &it->second;
}

int CueLexicon::OrdinalOf(const std::string& w) const {
  auto it = ordinals_.find(w);
  return it == ordinals_.end() ? -1 : it->second;
}

int CueLexicon::NumberOf(const std::string& w) const {
  if (w.size() == 1 && w[0] >= '1' && w[0] <= '9') return w[0] - '1';
  auto it = numbers_.find(w);
  return it == numbers_.end() ? -1 : it->second;
}

bool CueLexicon::PositionOf(const std::string& w, Position* out) const {
  auto it = positions_.find(w);
  if (it == positions_.end()) return false;
  *out = it->second;
  return true;
}

bool CueLexicon::SizeOf(const std::string& w, Position* out) const {
  auto it = sizes_.find(w);
  if (it == sizes_.end()) return false;
  *out = it->second;
  return true;
}

const RelationWord* CueLexicon::RelationOf(const std::string& w) const {
  auto it = relations_.find(w);
  return it == relations_.end() ? nullptr : &it->second;
}

std::vector<std::string> CueLexicon::RelationWords() const {
  std::vector<std::string> out;
  for (const auto& [word, relation] : relations_) out.push_back(word);
  return out;
}

}  // namespace dialogue
