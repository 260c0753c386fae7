#include "services/dialogue/interpret.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <map>
#include <set>

#include "absl/strings/str_join.h"
#include "services/dialogue/geometry.h"
#include "services/dialogue/question.h"
#include "services/dialogue/text.h"

namespace dialogue {
namespace {

using common::Attribute;
using common::AttributeKind;

// What a cue phrase says about the answer.
enum class Cue { kNone, kYes, kNo, kAny, kAbort, kUnsure };

struct CuePhrase {
  std::vector<std::string> words;
  Cue cue;
};

const std::vector<CuePhrase>& CuePhrases() {
  static const auto* phrases = [] {
    auto* p = new std::vector<CuePhrase>();
    auto add = [&](Cue cue, std::initializer_list<std::initializer_list<const char*>> list) {
      for (const auto& words : list) {
        CuePhrase phrase{{}, cue};
        for (const char* w : words) phrase.words.push_back(w);
        p->push_back(phrase);
      }
    };
    add(Cue::kAbort,
        {{"stop"}, {"cancel"}, {"forget"}, {"never", "mind"}, {"nevermind"}, {"abort"},
         {"quit"}, {"do", "n't", "bother"}, {"leave", "it"}, {"skip", "it"}, {"skip"},
         {"give", "up"}, {"drop", "it"}, {"halt"}, {"call", "it", "off"}, {"scrap", "that"},
         {"do", "nothing"}, {"nothing"}, {"do", "n't", "do", "anything"}, {"not", "anymore"},
         {"no", "longer"}, {"enough"}, {"abandon"}, {"terminate"}, {"myself"},
         {"let", "it", "be"}, {"no", "need"}, {"do", "n't", "need"}, {"not", "needed"},
         {"cancelled"}, {"end", "it"}, {"that", "'s", "all"}, {"do", "n't", "worry"},
         {"no", "worries"}, {"nvm"}, {"come", "back"}, {"go", "back"}, {"go", "home"}});
    add(Cue::kAny,
        {{"any"}, {"anyone"}, {"anything"}, {"either"}, {"whichever"}, {"whatever"},
         {"does", "n't", "matter"}, {"do", "n't", "matter"}, {"does", "not", "matter"},
         {"not", "matter"}, {"no", "matter"}, {"matter"}, {"do", "n't", "care"},
         {"does", "n't", "make", "a", "difference"}, {"no", "difference"},
         {"no", "preference"}, {"you", "choose"}, {"you", "pick"}, {"you", "decide"},
         {"up", "to", "you"}, {"you", "can", "choose"}, {"you", "can", "pick"},
         {"you", "can", "decide"}, {"you", "could", "choose"}, {"you", "could", "pick"},
         {"your", "pick"}, {"pick", "one"}, {"pick", "any"}, {"choose", "one"}, {"your", "choice"}, {"your", "call"}, {"both"}, {"random"},
         {"all", "the", "same"}, {"do", "n't", "mind"}, {"surprise", "me"},
         {"not", "important"}, {"no", "difference"}, {"all", "good"}, {"randomly"}});
    add(Cue::kNo,
        {{"no"}, {"nope"}, {"nah"}, {"nay"}, {"negative"}, {"not"}, {"n't"}, {"wrong"},
         {"incorrect"}, {"neither"}, {"none"}, {"no", "thanks"}, {"no", "thank", "you"},
         {"not", "really"}, {"no", "way"}, {"never"}, {"not", "that", "one"},
         {"wrong", "one"}, {"not", "it"}, {"other", "one"}, {"the", "other"}, {"not", "ok"},
         {"not", "okay"}, {"no", "good"}, {"do", "n't", "do", "it"}, {"not", "this", "one"}, {"mistake"}});
    add(Cue::kYes,
        {{"yes"}, {"yeah"}, {"yea"}, {"yep"}, {"yup"}, {"ya"}, {"yah"}, {"yess"}, {"yse"},
         {"sure"}, {"ok"}, {"okay"}, {"okey"}, {"okie"}, {"k"}, {"kk"}, {"fine"}, {"alright"},
         {"all", "right"}, {"correct"}, {"exactly"}, {"absolutely"}, {"definitely"},
         {"certainly"}, {"affirmative"}, {"indeed"}, {"perfect"}, {"great"}, {"good"},
         {"go", "ahead"}, {"go", "on"}, {"go", "for", "it"}, {"do", "it"}, {"proceed"},
         {"continue"}, {"carry", "on"}, {"sounds", "good"}, {"of", "course"}, {"why", "not"},
         {"please", "do"}, {"true"}, {"uh-huh"}, {"mhm"}, {"mm-hmm"}, {"that", "'s", "it"},
         {"that", "'s", "the", "one"}, {"that", "one"}, {"this", "one"}, {"works"},
         {"that", "'ll", "do"}, {"will", "do"}, {"bring", "it"}, {"take", "it"},
         {"grab", "it"}, {"get", "it"}, {"use", "it"}, {"pick", "it"}, {"good", "enough"},
         {"close", "enough"}, {"it", "is"}, {"it", "'s", "that", "one"}, {"right"},
         {"cool"}, {"yass"}, {"guess", "so"}, {"yeh"}, {"ye"},
         {"think", "so"}, {"i", "think", "so"}, {"suppose", "so"}, {"aye"}, {"totally"}, {"acceptable"}, {"agreed"}, {"yes", "please"}});
    add(Cue::kUnsure,
        {{"not", "sure"}, {"dunno"}, {"no", "idea"}, {"do", "n't", "know"}, {"what"},
         {"huh"}, {"pardon"}, {"repeat"}, {"unsure"}, {"not", "certain"}, {"idk"}});
    return p;
  }();
  return *phrases;
}

// Cue phrases by their first word, and every word that occurs in a cue.
struct CueIndex {
  std::map<std::string, std::vector<const CuePhrase*>> by_first;
  std::set<std::string> words;
};

const CueIndex& GetCueIndex() {
  static const CueIndex* index = [] {
    auto* idx = new CueIndex();
    for (const CuePhrase& p : CuePhrases()) {
      idx->by_first[p.words[0]].push_back(&p);
      idx->words.insert(p.words.begin(), p.words.end());
    }
    return idx;
  }();
  return *index;
}

int CuePriority(Cue c) {
  switch (c) {
    case Cue::kAbort: return 5;
    case Cue::kAny: return 4;
    case Cue::kUnsure: return 3;
    case Cue::kNo: return 2;
    case Cue::kYes: return 1;
    case Cue::kNone: return 0;
  }
  return 0;
}

// Position, ordinal, size and attribute words the interpreter knows (typo targets).
const std::vector<std::string>& LexiconWords() {
  static const auto* w = new std::vector<std::string>{
      "left", "right", "middle", "center", "centre", "closest", "nearest", "closer", "nearer",
      "front", "back", "rear", "farthest", "furthest", "farther", "further", "top", "upper",
      "bottom", "lower", "first", "second", "third", "fourth", "fifth", "last", "former",
      "latter", "final", "bigger", "biggest", "smaller", "smallest", "large", "larger",
      "largest", "small", "little", "tiny", "big", "tall", "taller", "leftmost", "rightmost",
      "other", "one", "ones", "red", "blue", "green", "yellow", "orange", "purple", "pink",
      "brown", "black", "white", "gray", "grey", "silver", "gold", "beige", "plastic", "metal",
      "wooden", "glass", "ceramic", "paper", "leather", "striped", "round", "square", "empty",
      "full", "open", "closed", "transparent", "steel", "dark", "light", "number", "option"};
  return *w;
}

// The fixed correction targets (lexicon rank 1, ordinary words rank 2), built once.
struct BaseTargets {
  std::vector<std::pair<std::string, int>> list;
  std::set<std::string> words;
};

const std::set<std::string>& KnownWords();
const std::set<std::string>& IgnoredWords();
const std::vector<CuePhrase>& CuePhrases();

const BaseTargets& GetBaseTargets() {
  static const BaseTargets* base = [] {
    auto* b = new BaseTargets();
    std::map<std::string, int> rank;
    auto add = [&](const std::string& w, int r) {
      auto it = rank.find(w);
      if (it == rank.end() || it->second > r) rank[w] = r;
    };
    for (const CuePhrase& p : CuePhrases()) {
      for (const std::string& w : p.words) {
        if (w.size() >= 2 && std::isalpha(static_cast<unsigned char>(w[0]))) add(w, 1);
      }
    }
    for (const std::string& w : LexiconWords()) add(w, 1);
    for (const std::string& w : KnownWords()) add(w, 2);
    for (const std::string& w : IgnoredWords()) {
      if (w.size() >= 3) add(w, 2);
    }
    for (const auto& [w, r] : rank) {
      b->list.push_back({w, r});
      b->words.insert(w);
    }
    return b;
  }();
  return *base;
}

const std::set<std::string>& OneWords() {
  static const auto* w = new std::set<std::string>{"one", "ones", "thing", "item", "object",
                                                   "stuff"};
  return *w;
}

// Words that carry neither a cue nor a reference.
const std::set<std::string>& IgnoredWords() {
  static const auto* w = new std::set<std::string>{
      "a", "an", "the", "this", "that", "these", "those", "it", "its", "of", "and", "or",
      "some", "my", "your", "me", "i", "you", "we", "is", "are", "was", "be", "'s", "'m",
      "'re", "'ve", "'ll", "'d", "there", "here", "just", "bring", "get", "take", "grab",
      "fetch", "pick", "give", "use", "want", "wanted", "meant", "mean", "like", "prefer",
      "choose", "go", "try", "look", "find", "check", "put", "place", "would", "should",
      "could", "can", "will", "have", "has", "do", "does", "did", "let", "think", "guess",
      "suppose", "instead", "rather", "then", "also", "actually", "really", "sorry", "oh",
      "um", "umm", "uh", "uhm", "hmm", "hm", "er", "erm", "well", "so", "maybe", "perhaps",
      "probably", "pls", "plz", "thanks", "thank", "thx", "ty", "robot", "buddy", "mate", "hey", "hi",
      "now", "again", "for", "to", "about", "kind", "sort", "need", "said", "say", "please",
      "ah", "ehm", "eh", "mm", "hmmm", "lol", "haha", "ya", "who", "which", "am", "being",
      "if", "with", "need", "like", "please", "yours", "ones", "one", "wait", "alright", "but",
      "only", "very", "quite", "pretty", "sorta", "kinda", "dear", "sir", "exactly", "gonna",
      "wanna", "how", "looks", "look", "seems", "guy", "fella", "hand", "side", "most", "you",
      "wo", "ca", "sha", "n't", "not", "no"};
  return *w;
}

// Everyday nouns and words that typo correction must not touch.
const std::set<std::string>& KnownWords() {
  static const auto* w = new std::set<std::string>{
      "plate", "place", "table", "chair", "sofa", "couch", "bed", "lamp", "light", "door",
      "window", "shelf", "desk", "sink", "fridge", "oven", "microwave", "laptop", "phone",
      "book", "books", "remote", "bottle", "glass", "mug", "cup", "bowl", "spoon", "fork",
      "knife", "box", "bag", "pillow", "cushion", "towel", "shoe", "shoes", "hat", "cap",
      "jacket", "shirt", "keys", "key", "pen", "pencil", "paper", "notebook", "tv",
      "television", "computer", "monitor", "keyboard", "mouse", "plant", "vase", "clock",
      "picture", "painting", "mirror", "counter", "kitchen", "bedroom", "bathroom", "floor",
      "wall", "corner", "toy", "ball", "can", "jar", "pot", "pan", "kettle", "toaster",
      "basket", "bin", "apple", "banana", "orange", "fruit", "bread", "sandwich", "water",
      "coffee", "tea", "milk", "juice", "wine", "beer", "soda", "container", "tray", "cloth",
      "blanket", "carpet", "rug", "curtain", "drawer", "cabinet", "cupboard", "stool",
      "bench", "bike", "umbrella", "wallet", "purse", "glasses", "watch", "charger",
      "cable", "speaker", "camera", "tablet", "printer", "scissors", "tape", "toothbrush",
      "soap", "shampoo", "candle", "flower", "flowers", "teddy", "bear", "doll", "card",
      "cards", "game", "letter", "package", "parcel", "thermos", "flask", "tumbler",
      "jug", "pitcher", "teapot", "napkin", "sponge", "brush", "comb", "handle", "lid",
      "there", "these", "those", "think", "guess", "thanks", "thank", "sorry", "maybe",
      "well", "rather", "instead", "actually", "really", "just", "mean", "meant", "want",
      "wanted", "bring", "grab", "fetch", "take", "give", "what", "when", "where", "that",
      "this", "then", "than", "them", "they", "their", "have", "with", "from", "into",
      "about", "like", "make", "need", "said", "some", "time", "very", "much", "many",
      "more", "most", "over", "only", "also", "back", "even", "here", "next", "near",
      "side", "hand", "less", "it's", "other", "another", "else", "picked", "looks",
      "look", "seems", "same", "would", "could", "should", "mine", "yours", "please",
      "later", "soon", "today", "tomorrow", "tonight", "first", "once", "still", "yet",
      "come", "leave", "stay", "search", "turn", "switch", "help", "keep", "show", "tell",
      "know", "see", "hold", "carry", "hand", "move", "walk", "drive", "stand", "sit", "drink",
      "eat", "wash", "clean", "dry", "fill", "pour", "open", "close", "read", "write", "play",
      "work", "home", "room", "living", "dining", "hall", "garage", "garden", "office"};
  return *w;
}

enum class RefKind { kOrdinal, kPosition, kSize };

struct PositionalCue {
  RefKind kind;
  Position position = Position::kLeft;
  int ordinal = -1;        // 0-based; -2 for "last".
  bool from_right = false; // "second from the right".
  bool from_side = false;  // "second from the left/right" (by boxes, not by options).
};

int OrdinalOf(const std::string& t) {
  static const auto* m = new std::map<std::string, int>{
      {"first", 0},  {"1st", 0},     {"second", 1}, {"2nd", 1},   {"third", 2},
      {"3rd", 2},    {"fourth", 3},  {"4th", 3},    {"fifth", 4}, {"5th", 4},
      {"last", -2},  {"former", 0},  {"latter", -2}, {"final", -2}};
  auto it = m->find(t);
  return it == m->end() ? -1 : it->second;
}

int NumberOf(const std::string& t) {
  if (t.size() == 1 && t[0] >= '1' && t[0] <= '9') return t[0] - '1';
  static const auto* m = new std::map<std::string, int>{
      {"two", 1}, {"three", 2}, {"four", 3}, {"five", 4}};
  auto it = m->find(t);
  return it == m->end() ? -1 : it->second;
}

bool PositionOf(const std::string& t, Position* p) {
  static const auto* m = new std::map<std::string, Position>{
      {"left", Position::kLeft},         {"leftmost", Position::kLeft},
      {"left-hand", Position::kLeft},    {"lefthand", Position::kLeft},
      {"rightmost", Position::kRight},   {"right-hand", Position::kRight},
      {"middle", Position::kMiddle},     {"center", Position::kMiddle},
      {"centre", Position::kMiddle},     {"central", Position::kMiddle},
      {"closest", Position::kClosest},   {"nearest", Position::kClosest},
      {"closer", Position::kClosest},    {"nearer", Position::kClosest},
      {"front", Position::kClosest},     {"back", Position::kFarthest},
      {"rear", Position::kFarthest},     {"farthest", Position::kFarthest},
      {"furthest", Position::kFarthest}, {"farther", Position::kFarthest},
      {"further", Position::kFarthest},  {"far", Position::kFarthest},
      {"top", Position::kTop},           {"upper", Position::kTop},
      {"higher", Position::kTop},        {"highest", Position::kTop},
      {"bottom", Position::kBottom},     {"lower", Position::kBottom},
      {"lowest", Position::kBottom},     {"near", Position::kClosest},
      {"close", Position::kClosest}};
  auto it = m->find(t);
  if (it == m->end()) return false;
  *p = it->second;
  return true;
}

bool SizeOf(const std::string& t, Position* p) {
  static const auto* big = new std::set<std::string>{
      "big", "bigger", "biggest", "large", "larger", "largest", "huge", "giant", "tall",
      "taller", "tallest", "long", "longer", "longest"};
  static const auto* small = new std::set<std::string>{
      "small", "smaller", "smallest", "little", "tiny", "short", "shorter", "shortest",
      "mini"};
  if (big->count(t)) {
    *p = Position::kBiggest;
    return true;
  }
  if (small->count(t)) {
    *p = Position::kSmallest;
    return true;
  }
  return false;
}

bool IsDeterminer(const std::string& t) {
  return t == "the" || t == "a" || t == "an" || t == "my" || t == "that" || t == "this" ||
         t == "your" || t == "some";
}

bool IsPunct(const std::string& t) {
  return t.size() == 1 && std::ispunct(static_cast<unsigned char>(t[0]));
}

// Collapses runs of three or more equal letters: "nooo" -> "no", "yesss" -> "yes".
std::string CollapseRuns(const std::string& t) {
  std::string out;
  for (size_t i = 0; i < t.size(); ++i) {
    size_t j = i;
    while (j < t.size() && t[j] == t[i]) ++j;
    out.append(j - i >= 3 ? 1 : j - i, t[i]);
    i = j - 1;
  }
  return out;
}

class Reader {
 public:
  Reader(const InterpretInput& in, const InterpretOptions& options) : in_(in), options_(options) {
    argument_ = CompleteArgument(in.argument);
    for (const Candidate& c : in.candidates) candidates_.push_back(CompleteCandidate(c));
    for (const Option& o : in.question.options) {
      if (o.candidate_index >= 0 && o.candidate_index < static_cast<int>(candidates_.size())) {
        considered_.push_back(o.candidate_index);
      }
    }
    if (considered_.empty()) {
      for (size_t i = 0; i < candidates_.size(); ++i) considered_.push_back(static_cast<int>(i));
    }
    for (const Candidate& c : candidates_) {
      caption_words_.push_back({});
      for (const std::string& t : Tokenize(c.caption)) caption_words_.back().insert(Singular(t));
      for (const Attribute& a : c.attributes) {
        for (const std::string& w : AttributeWords(a.text)) caption_words_.back().insert(w);
      }
    }
  }

  Interpretation Run() {
    Prepare();
    FindCues();
    FindReferences();
    return Decide();
  }

 private:
  // Tokenise, collapse letter runs and correct typos.
  void Prepare() {
    std::vector<std::string> raw = Tokenize(in_.answer);
    if (in_.annotated.has_value() && !in_.annotated->tokens.empty()) {
      raw.clear();
      for (const common::Token& t : in_.annotated->tokens) raw.push_back(t.text);
    }
    // Correction targets by preference: words of this scene (captions and
    // argument, rank 0), then the interpreter's own lexicon (1), then ordinary
    // words (2), so "gess" becomes "guess", not "yess".
    std::vector<std::pair<std::string, int>> targets;
    std::set<std::string> scene;
    for (const Candidate& c : candidates_) {
      for (const std::string& t : Tokenize(c.caption)) {
        if (t.size() >= 3 && !IsFunctionWord(t) && scene.insert(t).second) targets.push_back({t, 0});
      }
    }
    for (const std::string& t : Tokenize(argument_.text)) {
      if (t.size() >= 3 && !IsFunctionWord(t) && scene.insert(t).second) targets.push_back({t, 0});
    }
    const BaseTargets& base = GetBaseTargets();
    auto known = [&](const std::string& w) { return scene.count(w) || base.words.count(w); };
    for (std::string t : raw) {
      t = CollapseRuns(t);
      // "whiteone", "leftone": a known word glued to "one".
      for (const char* one : {"ones", "one"}) {
        const size_t n = std::strlen(one);
        if (t.size() >= n + 3 && t.compare(t.size() - n, n, one) == 0) {
          const std::string head = t.substr(0, t.size() - n);
          Position p;
          if (scene.count(head) || AttributeKindOf(head) != AttributeKind::kUnspecified ||
              PositionOf(head, &p) || OrdinalOf(head) != -1 || head == "right") {
            tokens_.push_back(head);
            t = one;
            break;
          }
        }
      }
      const bool skip = IsPunct(t) || known(t) || known(Singular(t)) ||
                        IgnoredWords().count(t) || std::isdigit(static_cast<unsigned char>(t[0]));
      if (options_.correct_typos && !skip) {
        std::string best = Correct(t, targets, base.list);
        if (!best.empty()) {
          ++corrections_;
          for (const std::string& piece : Tokenize(best)) tokens_.push_back(piece);
          continue;
        }
      }
      tokens_.push_back(t);
    }
    cue_.assign(tokens_.size(), Cue::kNone);
  }

  // The closest target within AllowedEdits(t); for 2-3 letter words a
  // same-initial target of at most two more letters that contains it in order
  // ("ys" -> "yes", "wht" -> "white"), from the scene or the lexicon only.
  // Ties go to the preferred rank, then to a same first letter. "" when none.
  static std::string Correct(const std::string& t,
                             const std::vector<std::pair<std::string, int>>& scene,
                             const std::vector<std::pair<std::string, int>>& base) {
    std::string best;
    int best_key = 1 << 30;
    for (const auto* list : {&scene, &base}) {
    for (const auto& [cand, rank] : *list) {
      const int len_diff = std::abs(static_cast<int>(cand.size()) - static_cast<int>(t.size()));
      int d = -1;
      if (t.size() <= 3) {
        // Only vowel-less slips ("ys", "wht", "rd"); real short words stay.
        static const auto* keep = new std::set<std::string>{
            "my", "by", "hmm", "hm", "shh", "mm", "mhm", "thx", "ty", "sry", "pls", "plz",
            "k", "kk", "ok", "ty", "brb", "lol", "idk", "nvm", "pfft", "psst", "tv"};
        if (keep->count(t)) continue;
        // A three-letter word with a vowel may only have lost one letter
        // ("blu" -> "blue", "sue" -> "sure").
        if (t.find_first_of("aeiou") != std::string::npos &&
            (t.size() != 3 || cand.size() != 4)) {
          continue;
        }
        if (rank > 1 || cand[0] != t[0] || cand.size() <= t.size() || len_diff > 2) continue;
        size_t k = 0;
        for (char ch : cand) k += k < t.size() && ch == t[k];
        if (k != t.size()) continue;
        d = len_diff;
        const int key = rank * 100 + d * 10;  // Scene words first for short slips.
        if (key < best_key) {
          best_key = key;
          best = cand;
        }
        continue;
      } else {
        const int allowed = AllowedEdits(t.size());
        if (len_diff > allowed) continue;
        d = EditDistance(t, cand);
        if (d > allowed) continue;
      }
      const int key = d * 100 + rank * 10 + (cand[0] == t[0] ? 0 : 1);
      if (key < best_key) {
        best_key = key;
        best = cand;
      }
    }
    }
    return best;
  }

  bool PositionalRight(size_t i) const {
    const std::string& prev = i > 0 ? tokens_[i - 1] : "";
    const std::string& next = i + 1 < tokens_.size() ? tokens_[i + 1] : "";
    // Answering "which one?", a bare "right" is a side unless it is "that's right".
    if (in_.question.expected_answer == AnswerKind::kChoice && prev != "'s" && prev != "all" &&
        prev != "is" && prev != "that" && next != "," && next != "!") {
      return true;
    }
    return prev == "the" || prev == "far" || prev == "on" || prev == "to" || prev == "at" ||
           next == "one" || next == "ones" || next == "side" || next == "hand" ||
           next == "corner" || next == "of" || OneWords().count(next) ||
           AttributeKindOf(next) != AttributeKind::kUnspecified || IsObjectWord(next);
  }

  bool IsObjectWord(const std::string& t) const {
    if (t.empty()) return false;
    std::string s = Singular(t);
    if (SameObject(s, argument_.object_head)) return true;
    for (const Candidate& c : candidates_) {
      if (SameObject(s, c.object_head)) return true;
    }
    return false;
  }

  // Marks cue phrases, longest match first, higher priority on equal length.
  void FindCues() {
    for (size_t i = 0; i < tokens_.size();) {
      const CuePhrase* best = nullptr;
      auto first = GetCueIndex().by_first.find(tokens_[i]);
      if (first == GetCueIndex().by_first.end()) {
        ++i;
        continue;
      }
      for (const CuePhrase* phrase : first->second) {
        const CuePhrase& p = *phrase;
        if (i + p.words.size() > tokens_.size()) continue;
        bool match = true;
        for (size_t k = 0; k < p.words.size() && match; ++k) {
          match = tokens_[i + k] == p.words[k];
        }
        if (!match) continue;
        if (p.words[0] == "right" && PositionalRight(i)) continue;
        // "not the red one": a negated reference, not a plain "no".
        if ((p.words[0] == "not" || p.words[0] == "n't") && p.words.size() == 1 &&
            NegatesReference(i)) {
          negated_reference_ = true;
          continue;
        }
        if (!best || p.words.size() > best->words.size() ||
            (p.words.size() == best->words.size() && CuePriority(p.cue) > CuePriority(best->cue))) {
          best = &p;
        }
      }
      if (!best) {
        ++i;
        continue;
      }
      for (size_t k = 0; k < best->words.size(); ++k) cue_[i + k] = best->cue;
      cues_.push_back({i, best->cue});
      i += best->words.size();
    }
    // "don't bring anything", "not anything": nothing is wanted, so stop.
    for (auto& [pos, cue] : cues_) {
      if (cue != Cue::kAny || tokens_[pos] != "anything") continue;
      for (size_t k = pos >= 3 ? pos - 3 : 0; k < pos; ++k) {
        if (tokens_[k] == "n't" || tokens_[k] == "not") cue = Cue::kAbort;
      }
    }
    // A yes right after "not"/"n't" ("isn't fine", "not good") is a no.
    for (size_t k = 1; k < cues_.size(); ++k) {
      if (cues_[k].second == Cue::kYes && cues_[k - 1].second == Cue::kNo &&
          cues_[k].first - cues_[k - 1].first <= 2 &&
          (tokens_[cues_[k - 1].first] == "not" || tokens_[cues_[k - 1].first] == "n't")) {
        cues_[k].second = Cue::kNo;
      }
    }
  }

  bool NegatesReference(size_t i) const {
    for (size_t k = i + 1; k < tokens_.size() && k <= i + 3; ++k) {
      const std::string& t = tokens_[k];
      if (t == "the" || t == "a") continue;
      Position p;
      return AttributeKindOf(t) != AttributeKind::kUnspecified || PositionOf(t, &p) ||
             OrdinalOf(t) != -1 || IsObjectWord(t) || t == "right" || SizeOf(t, &p);
    }
    return false;
  }

  bool HasCue(Cue c) const {
    for (const auto& [pos, cue] : cues_) {
      if (cue == c) return true;
    }
    return false;
  }

  Cue LastYesNo() const {
    Cue last = Cue::kNone;
    for (const auto& [pos, cue] : cues_) {
      if (cue == Cue::kYes || cue == Cue::kNo) last = cue;
    }
    return last;
  }

  bool CandidateHasWord(int c, const std::string& word) const {
    return caption_words_[c].count(Singular(word)) > 0;
  }

  bool CandidateMatchesAttribute(int c, const std::string& attr) const {
    for (const Attribute& a : candidates_[c].attributes) {
      if (AttributeMatches(attr, a.text)) return true;
    }
    for (const std::string& w : AttributeWords(attr)) {
      if (!CandidateHasWord(c, w)) return false;
    }
    return true;
  }

  void FindReferences() {
    // Attributes named by the language service count too.
    // The annotation supplements the built-in lexicon: only attribute words the
    // lexicon does not know are taken from it, so "big", "left" or "last" keep
    // their geometric reading whatever the CRF labelled them.
    std::set<std::string> annotated_attribute_words;
    if (in_.annotated.has_value()) {
      for (const Attribute& a : in_.annotated->attributes) {
        std::vector<std::string> words = AttributeWords(a.text);
        bool unknown = !words.empty();
        for (const std::string& w : words) unknown &= !KnownToLexicon(w);
        if (!unknown) continue;
        attributes_.push_back(a.text);
        for (const std::string& w : words) annotated_attribute_words.insert(w);
      }
    }
    bool after_preposition = false;
    for (size_t i = 0; i < tokens_.size(); ++i) {
      const std::string& t = tokens_[i];
      const std::string& next = i + 1 < tokens_.size() ? tokens_[i + 1] : "";
      const std::string& next2 = i + 2 < tokens_.size() ? tokens_[i + 2] : "";
      if (cue_[i] != Cue::kNone && !(t == "right" && PositionalRight(i))) {
        // "other one" etc. are cues; "near"/"close" may still be positions.
        continue;
      }
      if (IsPunct(t)) {
        after_preposition = false;
        continue;
      }
      Position p;
      // "second from the left", "2nd from the right".
      int ord = OrdinalOf(t);
      if (ord == -1 && t == "number") {
        ord = next == "one" ? 0 : NumberOf(next);
        if (ord != -1) ++i;
      } else if (ord == -1 && (next == "one" || next.empty() || IsPunct(next))) {
        ord = NumberOf(t);
      }
      if (ord != -1) {
        PositionalCue cue{RefKind::kOrdinal};
        cue.ordinal = ord;
        if (next == "from" && (next2 == "the" || next2 == "left" || next2 == "right")) {
          std::string side = next2 == "the" && i + 3 < tokens_.size() ? tokens_[i + 3] : next2;
          if (side == "left" || side == "right") {
            cue.from_side = true;
            cue.from_right = side == "right";
            i += next2 == "the" ? 3 : 2;
          }
        }
        positional_.push_back(cue);
        continue;
      }
      // Spatial relations: "next to the laptop", "on the table", "in front of the tv".
      bool relation_word = t == "next" || t == "beside" || t == "behind" || t == "under" ||
                           t == "below" || t == "above" || t == "beneath" || t == "inside" ||
                           t == "between" || t == "against" || t == "underneath" ||
                           t == "atop" || t == "besides" || t == "by" || t == "on" ||
                           t == "in" || t == "at" || t == "from" || t == "near" ||
                           t == "close" || t == "with" || t == "left" || t == "right" ||
                           t == "front";
      if (relation_word && IsRelation(i)) {
        after_preposition = true;
        continue;
      }
      if (t == "far" && (next == "left" || next == "right" || next == "leftmost" ||
                         next == "rightmost")) {
        continue;  // "far right" is the rightmost.
      }
      const bool position_word = (t == "right" && PositionalRight(i)) || PositionOf(t, &p);
      if (!position_word && (relation_word || IsSpatialPreposition(t) || t == "to" || t == "of")) {
        continue;  // "on the left", "in the middle", "at the back".
      }
      if ((t == "right" && PositionalRight(i)) || PositionOf(t, &p)) {
        if (t == "right") p = Position::kRight;
        PositionalCue cue{RefKind::kPosition};
        cue.position = p;
        positional_.push_back(cue);
        continue;
      }
      if (annotated_attribute_words.count(t)) continue;  // Counted above.
      AttributeKind kind = AttributeKindOf(t);
      if (SizeOf(t, &p)) {
        bool on_candidate = false;
        for (int c : considered_) on_candidate |= CandidateHasWord(c, t);
        if (!on_candidate) {
          PositionalCue cue{RefKind::kSize};
          cue.position = p;
          positional_.push_back(cue);
          continue;
        }
      }
      if (kind != AttributeKind::kUnspecified && t != "on" && t != "off" &&
          !(t == "light" && AttributeKindOf(next) != AttributeKind::kColour &&
            !OneWords().count(next)) &&
          !after_preposition) {
        attributes_.push_back(t);
        continue;
      }
      if (OneWords().count(t) && RelativeClauseAfter(i)) clause_ = true;
      if (OneWords().count(t) || IgnoredWords().count(t) || IsDeterminer(t)) continue;
      if (std::isdigit(static_cast<unsigned char>(t[0]))) continue;
      std::string s = Singular(t);
      // "the mauve one": an unknown word right before "one" modifies it.
      if (!after_preposition && OneWords().count(next) && !IsObjectWord(t)) {
        attributes_.push_back(t);
        continue;
      }
      if (after_preposition) {
        landmarks_.push_back(s);
        continue;
      }
      if (IsObjectWord(t)) {
        objects_.push_back(s);
        continue;
      }
      // A word the captions use besides head and attributes ("water" in "a
      // metal water bottle") refers to the candidates that have it.
      bool in_caption = false;
      for (int c : considered_) in_caption |= CandidateHasWord(c, s);
      if (in_caption) {
        attributes_.push_back(s);
        continue;
      }
      // An unknown word reads as a new object when something marks it as a noun:
      // a determiner or an attribute before it ("the mug", "a green bottle").
      bool marked = false;
      size_t k = i;
      while (k > 0 && AttributeKindOf(tokens_[k - 1]) != AttributeKind::kUnspecified) {
        marked = true;
        --k;
      }
      if (k > 0 && IsDeterminer(tokens_[k - 1]) && tokens_[k - 1] != "that" &&
          tokens_[k - 1] != "this") {
        marked = true;
      }
      if (marked || (in_.annotated.has_value() && SameObject(s, in_.annotated->object_head))) {
        novel_objects_.push_back(s);
      } else {
        unknown_words_.push_back(t);
      }
    }
  }

  // True for words the built-in tables give a meaning: attributes, positions,
  // sizes, ordinals, "one" words, cue words and ignored words.
  static bool KnownToLexicon(const std::string& w) {
    Position p;
    if (AttributeKindOf(w) != AttributeKind::kUnspecified || PositionOf(w, &p) || SizeOf(w, &p) ||
        OrdinalOf(w) != -1 || OneWords().count(w) || IgnoredWords().count(w) || w == "left" ||
        w == "right") {
      return true;
    }
    return GetCueIndex().words.count(w) > 0;
  }

  // "the one i use for coffee", "the one that has a lid": a clause after "one"
  // describes the object in words the interpreter cannot match to a candidate.
  bool RelativeClauseAfter(size_t i) const {
    if (i + 2 >= tokens_.size()) return false;
    static const auto* openers = new std::set<std::string>{
        "i", "you", "we", "that", "which", "who", "my", "he", "she", "they"};
    return openers->count(tokens_[i + 1]) > 0 && !IsPunct(tokens_[i + 2]);
  }

  // True when tokens_[i] starts a relation to a landmark (a noun follows after
  // optional "to"/"of"/determiners/attributes), as opposed to a position
  // ("on the left", "the one in front", "the near one").
  bool IsRelation(size_t i) const {
    const std::string& t = tokens_[i];
    size_t k = i + 1;
    if ((t == "left" || t == "right" || t == "front") &&
        (k >= tokens_.size() || tokens_[k] != "of")) {
      return false;
    }
    bool saw_link = false;
    while (k < tokens_.size() &&
           (tokens_[k] == "to" || tokens_[k] == "of" || IsDeterminer(tokens_[k]) ||
            AttributeKindOf(tokens_[k]) != AttributeKind::kUnspecified)) {
      saw_link = true;
      ++k;
    }
    if ((t == "near" || t == "close" || t == "next") && !saw_link && k < tokens_.size() &&
        OneWords().count(tokens_[k])) {
      return false;  // "the near one"
    }
    if (k >= tokens_.size()) return false;
    const std::string& head = tokens_[k];
    Position p;
    if (head == "left" || head == "right" || PositionOf(head, &p) || IsPunct(head) ||
        OneWords().count(head) || IgnoredWords().count(head) || OrdinalOf(head) != -1) {
      return false;
    }
    return true;
  }

  // Applies the references to the considered candidates. Returns the remaining
  // set (in option order) and whether any reference applied.
  std::vector<int> Resolve(bool* applied) const {
    std::vector<int> s = considered_;
    *applied = false;
    if (!attributes_.empty()) {
      std::vector<int> best;
      int best_n = 0;
      for (int c : s) {
        int n = 0;
        for (const std::string& a : attributes_) n += CandidateMatchesAttribute(c, a);
        if (n > best_n) {
          best_n = n;
          best.clear();
        }
        if (n == best_n && n > 0) best.push_back(c);
      }
      if (best_n > 0) {
        s = best;
        *applied = true;
      }
    }
    if (!objects_.empty()) {
      std::vector<int> keep;
      for (int c : s) {
        for (const std::string& o : objects_) {
          if (SameObject(o, candidates_[c].object_head)) {
            keep.push_back(c);
            break;
          }
        }
      }
      if (!keep.empty() && keep.size() < s.size()) {
        s = keep;
        *applied = true;
      }
    }
    if (!landmarks_.empty()) {
      std::vector<int> keep;
      for (int c : s) {
        for (const std::string& l : landmarks_) {
          bool hit = CandidateHasWord(c, l);
          for (const std::string& w : caption_words_[c]) hit |= SameObject(l, w);
          if (hit) {
            keep.push_back(c);
            break;
          }
        }
      }
      if (!keep.empty()) {
        s = keep;
        *applied = true;
      }
    }
    for (const PositionalCue& cue : positional_) {
      if (s.empty()) break;
      std::vector<Box> boxes;
      for (int c : s) boxes.push_back(candidates_[c].box);
      int pick = -1;
      if (cue.kind == RefKind::kOrdinal) {
        if (cue.from_side) {
          pick = PickNthFrom(boxes, cue.ordinal, cue.from_right);
        } else if (cue.ordinal == -2) {
          pick = static_cast<int>(s.size()) - 1;
        } else if (cue.ordinal < static_cast<int>(s.size())) {
          pick = cue.ordinal;
        }
      } else {
        pick = PickByPosition(boxes, cue.position, in_.image_width);
      }
      *applied = true;
      if (pick >= 0) s = {s[pick]};
    }
    return s;
  }

  // An attribute no candidate has, other than one the argument already named
  // (repeating the request is not a new description).
  bool NovelAttribute() const {
    for (const std::string& a : attributes_) {
      bool in_argument = false;
      for (const Attribute& w : argument_.attributes) in_argument |= AttributeMatches(a, w.text);
      if (in_argument) continue;
      bool anywhere = false;
      for (size_t c = 0; c < candidates_.size(); ++c) {
        anywhere |= CandidateMatchesAttribute(static_cast<int>(c), a);
      }
      if (!anywhere) return true;
    }
    return false;
  }

  bool LandmarkUnmatched() const {
    for (const std::string& l : landmarks_) {
      bool hit = false;
      for (int c : considered_) hit |= CandidateHasWord(c, l);
      if (!hit) return true;
    }
    return false;
  }

  // True when the answer names an attribute of the argument that the offered
  // candidate contradicts with another attribute of the same kind (AM).
  bool InsistsOnArgument() const {
    if (considered_.size() != 1) return false;
    const Candidate& c = candidates_[considered_[0]];
    for (const std::string& a : attributes_) {
      for (const Attribute& w : argument_.attributes) {
        if (!AttributeMatches(a, w.text) || CandidateMatchesAttribute(considered_[0], a)) continue;
        for (const Attribute& seen : c.attributes) {
          if (seen.kind == w.kind && seen.kind != AttributeKind::kUnspecified) return true;
        }
      }
    }
    return false;
  }

  // A question back ("are you sure it's brown?", "which one is the tv one?"):
  // ends with "?" and opens, after fillers, with an auxiliary or a wh-word.
  bool CounterQuestion() const {
    if (tokens_.empty() || tokens_.back() != "?") return false;
    static const auto* openers = new std::set<std::string>{
        "is", "are", "was", "were", "do", "does", "did", "can", "could", "would", "will",
        "should", "which", "what", "why", "how", "where", "who", "have", "has", "am"};
    static const auto* fillers = new std::set<std::string>{
        "um", "umm", "uh", "uhm", "hmm", "hm", "er", "erm", "well", "so", "oh", "ah", "but",
        "and", ",", "wait", "sorry"};
    for (const std::string& t : tokens_) {
      if (fillers->count(t)) continue;
      return openers->count(t) > 0;
    }
    return false;
  }

  // The answer's description with cue words, fillers and punctuation removed,
  // "one" replaced by the argument's object: "no, the green one" -> "the green cup".
  std::string Description() const {
    std::vector<std::string> words;
    bool started = false;
    for (size_t i = 0; i < tokens_.size(); ++i) {
      const std::string& t = tokens_[i];
      if (IsPunct(t)) continue;
      if (cue_[i] == Cue::kYes || cue_[i] == Cue::kNo || cue_[i] == Cue::kAny) {
        if (!(t == "right" || t == "near" || t == "close")) continue;
      }
      if (!started) {
        Position p;
        bool content = IsDeterminer(t) || AttributeKindOf(t) != AttributeKind::kUnspecified ||
                       PositionOf(t, &p) || OrdinalOf(t) != -1 || OneWords().count(t) ||
                       !IgnoredWords().count(t);
        if (!content || t == "that" || t == "this" || t == "some") continue;
        started = true;
      }
      words.push_back(t);
    }
    while (!words.empty() &&
           (words.back() == "instead" || words.back() == "please" || words.back() == "then" ||
            words.back() == "rather" || words.back() == "thanks" || IsPunct(words.back()))) {
      words.pop_back();
    }
    const std::string head = argument_.object_head.empty() ? "one" : argument_.object_head;
    bool has_object = !objects_.empty() || !novel_objects_.empty();
    if (!has_object) {
      bool replaced = false;
      for (std::string& w : words) {
        if (OneWords().count(w) && !replaced) {
          w = head;
          replaced = true;
        }
      }
      if (!replaced) {
        // Put the head after the last attribute or position word before a relation.
        size_t at = words.size();
        for (size_t k = 0; k < words.size(); ++k) {
          if (IsSpatialPreposition(words[k]) && k > 0) {
            at = k;
            break;
          }
        }
        words.insert(words.begin() + at, head);
      }
    }
    if (words.empty() || !IsDeterminer(words[0])) words.insert(words.begin(), "the");
    return absl::StrJoin(words, " ");
  }

  Interpretation Decide() const {
    Interpretation r;
    float base = std::max(0.3f, 0.95f - 0.1f * corrections_);
    bool applied = false;
    std::vector<int> s = Resolve(&applied);
    bool unique = applied && s.size() == 1;
    std::vector<int> complement;
    if (negated_reference_ && applied) {
      for (int c : considered_) {
        if (std::find(s.begin(), s.end(), c) == s.end()) complement.push_back(c);
      }
    }
    const bool novel = !novel_objects_.empty() || NovelAttribute() || LandmarkUnmatched();
    const bool relation = !landmarks_.empty();
    const AnswerKind expected = in_.question.expected_answer;
    const bool any_reference = applied || novel || relation || !objects_.empty() ||
                               !attributes_.empty() || !positional_.empty();

    if (HasCue(Cue::kAbort)) {
      r.act = Act::kAbort;
      r.confidence = base;
      return r;
    }
    if (CounterQuestion()) {
      r.act = Act::kUnclear;
      r.confidence = 0.5f;
      return r;
    }
    if (novel || relation || (clause_ && !unique)) {
      r.act = Act::kRephrase;
      r.new_description = Description();
      if (unique && !novel) r.choice = s[0];
      r.confidence = base * 0.9f;
      return r;
    }
    if (HasCue(Cue::kAny) && !unique) {
      r.act = Act::kAny;
      r.confidence = base;
      return r;
    }
    // Answering "what should I do?", naming an object or an attribute describes
    // what to ground next ("the mug instead").
    if (expected == AnswerKind::kDescription && any_reference && !negated_reference_) {
      r.act = Act::kRephrase;
      r.new_description = Description();
      if (unique) r.choice = s[0];
      r.confidence = base * 0.9f;
      return r;
    }
    const Cue yes_no = LastYesNo();
    // Answering "it's blue, should I continue?" with the requested attribute
    // ("i really wanted red") insists on the request: a no.
    if (expected == AnswerKind::kYesNo && yes_no != Cue::kYes && InsistsOnArgument()) {
      r.act = Act::kDeny;
      r.confidence = base * 0.8f;
      return r;
    }
    if (negated_reference_ && applied) {
      if (expected == AnswerKind::kChoice && complement.size() == 1) {
        r.act = Act::kSelect;
        r.choice = complement[0];
      } else {
        r.act = Act::kDeny;
      }
      r.confidence = base * 0.9f;
      return r;
    }
    if (unique) {
      r.confidence = base;
      if (expected == AnswerKind::kYesNo && yes_no == Cue::kYes) {
        r.act = Act::kAffirm;
      } else if (expected == AnswerKind::kYesNo && yes_no == Cue::kNo) {
        r.act = Act::kDeny;
      } else {
        r.act = Act::kSelect;
        r.choice = s[0];
      }
      return r;
    }
    if (yes_no == Cue::kYes && !HasCue(Cue::kUnsure)) {
      r.act = Act::kAffirm;
      r.confidence = base * (applied ? 0.7f : 1.0f);
      return r;
    }
    if (yes_no == Cue::kNo) {
      r.act = Act::kDeny;
      r.confidence = base * (applied ? 0.7f : 1.0f);
      return r;
    }
    if (BareHedge()) {
      r.act = Act::kAffirm;  // "i guess", "probably": a reluctant yes.
      r.confidence = 0.5f;
      return r;
    }
    r.act = Act::kUnclear;
    r.confidence = 0.3f;
    return r;
  }

  // True when the whole answer is a hedge that leans to yes: "i guess",
  // "probably", "i suppose". Answering a yes/no question only.
  bool BareHedge() const {
    if (in_.question.expected_answer != AnswerKind::kYesNo) return false;
    static const auto* hedge = new std::set<std::string>{"guess", "suppose", "probably",
                                                         "presumably", "likely"};
    static const auto* glue = new std::set<std::string>{"i", "um", "umm", "uh", "hmm", "well",
                                                        "oh", "er", "erm", "so", "then"};
    bool leaning = false;
    for (const std::string& t : tokens_) {
      if (IsPunct(t) || glue->count(t)) continue;
      if (!hedge->count(t)) return false;
      leaning = true;
    }
    return leaning;
  }

  const InterpretInput& in_;
  const InterpretOptions& options_;
  common::AnnotatedPhrase argument_;
  std::vector<Candidate> candidates_;
  std::vector<std::set<std::string>> caption_words_;
  std::vector<int> considered_;  // Candidate indices in option order.
  std::vector<std::string> tokens_;
  std::vector<Cue> cue_;
  std::vector<std::pair<size_t, Cue>> cues_;
  bool negated_reference_ = false;
  bool clause_ = false;  // A relative clause after "one" (RelativeClauseAfter).
  int corrections_ = 0;
  std::vector<std::string> attributes_, objects_, novel_objects_, landmarks_, unknown_words_;
  std::vector<PositionalCue> positional_;
};

}  // namespace

Interpretation Interpret(const InterpretInput& input, const InterpretOptions& options) {
  return Reader(input, options).Run();
}

}  // namespace dialogue
