#include "services/language/features.h"

#include <link-grammar/link-includes.h>

#include <algorithm>
#include <cstring>

#include "absl/container/flat_hash_set.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/string_view.h"
#include "absl/synchronization/mutex.h"
#include "lexicon/lexicon.h"

namespace language {
namespace {

// Closed-class words: their POS is "x" whatever WordNet says ("a" is a noun there).
const absl::flat_hash_set<std::string>& ClosedClass() {
  static const auto* set = new absl::flat_hash_set<std::string>{
      "a", "an", "the", "this", "that", "these", "those", "some", "any", "my", "your", "his",
      "her", "its", "our", "their", "on", "in", "at", "of", "to", "from", "with", "by", "near",
      "under", "over", "behind", "beside", "between", "into", "onto", "inside", "next",
      "above", "below", "against", "across", "around", "for", "and", "or", "but", "is", "are",
      "was", "were", "be", "been", "am", "'s", "'m", "'re", "n't", "i", "you", "he", "she",
      "it", "we", "they", "me", "him", "us", "them", "there", "here", "which", "who", "what",
      "where", "please", "can", "could", "would", "will", "shall", "should", "may", "might",
      "must", "do", "does", "did", "not", "no", "if", "whether", "then", "so", "as", "than",
      ",", ".", "!", "?", ";", ":", "up", "down", "off", "out", "toward", "towards", "through",
      "along", "beneath", "underneath", "atop", "upon", "within", "via", "'ll", "'d", "'ve"};
  return *set;
}

}  // namespace

bool IsClosedClass(const std::string& word) { return ClosedClass().contains(word); }

namespace {

std::string Shape(const std::string& w) {
  std::string s;
  for (char c : w) {
    char k = absl::ascii_isdigit(static_cast<unsigned char>(c))   ? 'd'
             : absl::ascii_isalpha(static_cast<unsigned char>(c)) ? 'a'
             : (c == '-')                                         ? '-'
                                                                  : 'o';
    if (s.empty() || s.back() != k) s.push_back(k);
  }
  return s;
}

void SilentLgError(lg_errinfo*, void*) {}

}  // namespace

// Link-grammar with deterministic options and a time limit; one parse at a time.
class LinkGrammarParser {
 public:
  static std::unique_ptr<LinkGrammarParser> Open() {
    lg_error_set_handler(&SilentLgError, nullptr);
    Dictionary dict = dictionary_create_lang("en");
    if (dict == nullptr) return nullptr;
    auto p = std::unique_ptr<LinkGrammarParser>(new LinkGrammarParser());
    p->dict_ = dict;
    p->opts_ = parse_options_create();
    parse_options_set_verbosity(p->opts_, 0);
    parse_options_set_linkage_limit(p->opts_, 16);
    parse_options_set_max_parse_time(p->opts_, 1);
    parse_options_set_repeatable_rand(p->opts_, true);
    parse_options_set_spell_guess(p->opts_, 0);
    parse_options_set_islands_ok(p->opts_, true);
    parse_options_set_display_morphology(p->opts_, 0);
    return p;
  }
  ~LinkGrammarParser() {
    if (opts_ != nullptr) parse_options_delete(opts_);
    if (dict_ != nullptr) dictionary_delete(dict_);
  }

  // Fills link_left/link_right/lg_pos of `tokens` when the parse aligns 1:1.
  void Parse(std::vector<TokenInfo>* tokens) {
    absl::MutexLock lock(&mu_);
    thread_local bool handler_set = false;
    if (!handler_set) {
      lg_error_set_handler(&SilentLgError, nullptr);
      handler_set = true;
    }
    std::vector<std::string> words;
    for (const TokenInfo& t : *tokens) words.push_back(t.word);
    const std::string text = absl::StrJoin(words, " ");
    Sentence sent = sentence_create(text.c_str(), dict_);
    if (sent == nullptr) return;
    if (sentence_split(sent, opts_) < 0) {
      sentence_delete(sent);
      return;
    }
    parse_options_set_min_null_count(opts_, 0);
    parse_options_set_max_null_count(opts_, 0);
    int n = sentence_parse(sent, opts_);
    if (n <= 0) {  // Fragments ("a cup on the table") need null links.
      parse_options_set_min_null_count(opts_, 1);
      parse_options_set_max_null_count(opts_, static_cast<int>(words.size()));
      n = sentence_parse(sent, opts_);
    }
    if (n > 0) {
      Linkage linkage = linkage_create(0, sent, opts_);
      if (linkage != nullptr) {
        Fill(linkage, tokens);
        linkage_delete(linkage);
      }
    }
    sentence_delete(sent);
  }

 private:
  LinkGrammarParser() = default;
  static void Fill(Linkage linkage, std::vector<TokenInfo>* tokens) {
    const int nw = static_cast<int>(linkage_get_num_words(linkage));
    const int n = static_cast<int>(tokens->size());
    // Words: LEFT-WALL, the tokens, (RIGHT-WALL).
    if (nw != n + 1 && nw != n + 2) return;
    for (int i = 0; i < n; ++i) {
      const char* w = linkage_get_word(linkage, i + 1);
      if (w == nullptr) continue;
      const char* dot = std::strrchr(w, '.');
      if (dot != nullptr && dot[1] != '\0' && w[0] != '[') (*tokens)[i].lg_pos = dot + 1;
      if (w[0] == '[') (*tokens)[i].lg_pos = "null";
      (*tokens)[i].lg_pos = (*tokens)[i].lg_pos.substr(0, 2);
    }
    const int links = linkage_get_num_links(linkage);
    for (int k = 0; k < links; ++k) {
      const int l = static_cast<int>(linkage_get_link_lword(linkage, k)) - 1;
      const int r = static_cast<int>(linkage_get_link_rword(linkage, k)) - 1;
      std::string label = linkage_get_link_label(linkage, k);
      // Major link type: leading capitals ("Ds**c" -> "Ds" -> "D").
      size_t cut = 0;
      while (cut < label.size() && absl::ascii_isupper(static_cast<unsigned char>(label[cut]))) {
        ++cut;
      }
      label = label.substr(0, std::max<size_t>(cut, 1));
      const int other_r = r < n ? r : -1;
      if (r >= 0 && r < n) (*tokens)[r].links.emplace_back(label, l);
      if (l >= 0 && l < n) (*tokens)[l].links.emplace_back(label, other_r);
    }
    // Labels of the links to the nearest word on each side.
    for (int i = 0; i < n; ++i) {
      TokenInfo& t = (*tokens)[i];
      int best_left = -1, best_right = n + 1;
      for (const auto& [label, other] : t.links) {
        if (other >= 0 && other < i && other > best_left) {
          best_left = other;
          t.link_left = label;
        }
        if (other > i && other < best_right) {
          best_right = other;
          t.link_right = label;
        }
      }
    }
  }

  absl::Mutex mu_;
  Dictionary dict_ = nullptr;
  Parse_Options opts_ = nullptr;
};

FeatureExtractor::~FeatureExtractor() = default;

absl::StatusOr<std::unique_ptr<FeatureExtractor>> FeatureExtractor::Create(
    const WordNet* wordnet, bool use_link_grammar) {
  std::unique_ptr<FeatureExtractor> fx(new FeatureExtractor());
  fx->wordnet_ = wordnet;
  if (use_link_grammar) {
    fx->parser_ = LinkGrammarParser::Open();
    if (fx->parser_ == nullptr) {
      return absl::FailedPreconditionError(
          "link-grammar: cannot open the English dictionary (install "
          "link-grammar-dictionaries-en)");
    }
  }
  return fx;
}

std::vector<TokenInfo> FeatureExtractor::Analyze(const std::vector<std::string>& words) const {
  std::vector<TokenInfo> out(words.size());
  for (size_t i = 0; i < words.size(); ++i) {
    TokenInfo& t = out[i];
    t.word = words[i];
    const bool closed = ClosedClass().contains(t.word);
    t.wn_mask = (closed || t.word.size() > 64) ? 0 : wordnet_->PosMask(t.word);
    char pos = 'x';
    if (!closed && t.wn_mask != 0) {
      const std::string& prev = i > 0 ? words[i - 1] : std::string();
      const bool verb_slot = i == 0 || prev == "please" || prev == "you" || prev == "and" ||
                             prev == "then" || prev == "to" || prev == "'ll" || prev == "i" ||
                             prev == "we" || prev == "now" || prev == "just" || prev == "also" ||
                             prev == "," || prev == "first" || prev == "kindly" ||
                             prev == "robot" || prev == "mind" || prev == "go" ||
                             prev == "come";
      if ((t.wn_mask & kWnVerb) && verb_slot) {
        pos = 'v';
      } else if ((t.wn_mask & kWnAdj) &&
                 lexicon::Lexicon::Get().KindOf(t.word) != common::AttributeKind::kUnspecified) {
        pos = 'a';
      } else if (t.wn_mask & kWnNoun) {
        pos = 'n';
      } else if (t.wn_mask & kWnAdj) {
        pos = 'a';
      } else if (t.wn_mask & kWnVerb) {
        pos = 'v';
      } else {
        pos = 'r';
      }
    }
    t.pos = std::string(1, pos);
    t.lemma = pos == 'x' ? t.word : wordnet_->Lemma(t.word, pos);
    if (t.lemma.empty()) t.lemma = t.word;
    if (pos != 'x') t.lexfile = wordnet_->LexFile(t.lemma, pos);
  }
  if (parser_ != nullptr && !out.empty() && out.size() <= 60) parser_->Parse(&out);
  return out;
}

namespace {

// The token's own word: form, lemma, POS guesses, lexicon kind, suffixes, shape.
void AddWordFeatures(const TokenInfo& t, common::AttributeKind kind,
                     std::vector<std::string>* f) {
  f->push_back("b");
  f->push_back(absl::StrCat("w=", t.word));
  f->push_back(absl::StrCat("l=", t.lemma));
  f->push_back(absl::StrCat("p=", t.pos));
  f->push_back(absl::StrCat("m=", t.wn_mask));
  if (!t.lexfile.empty()) f->push_back(absl::StrCat("lex=", t.lexfile));
  if (kind != common::AttributeKind::kUnspecified) {
    f->push_back(absl::StrCat("k=", common::AttributeKindName(kind)));
  }
  const absl::string_view w = t.word;
  if (w.size() > 3) {
    f->push_back(absl::StrCat("s3=", w.substr(w.size() - 3)));
    f->push_back(absl::StrCat("s2=", w.substr(w.size() - 2)));
  }
  f->push_back(absl::StrCat("sh=", Shape(t.word)));
}

// The neighbours two either side: lemma, POS, lexicographer file, kind
// (`kinds`: the lexicon kind of every token, looked up once).
void AddWindowFeatures(const std::vector<TokenInfo>& tokens,
                       const std::vector<common::AttributeKind>& kinds, int i,
                       bool link_grammar, std::vector<std::string>* f) {
  static constexpr int kOffsets[] = {-2, -1, 1, 2};
  static constexpr const char* kTags[] = {"[-2]", "[-1]", "[1]", "[2]"};
  const int n = static_cast<int>(tokens.size());
  for (int k = 0; k < 4; ++k) {
    const int j = i + kOffsets[k];
    const char* tag = kTags[k];
    if (j < 0 || j >= n) {
      f->push_back(absl::StrCat(tag, j < 0 ? "BOS" : "EOS"));
      continue;
    }
    const TokenInfo& u = tokens[j];
    f->push_back(absl::StrCat(tag, "l=", u.lemma));
    f->push_back(absl::StrCat(tag, "p=", u.pos));
    if (!u.lexfile.empty()) f->push_back(absl::StrCat(tag, "lex=", u.lexfile));
    if (kinds[j] != common::AttributeKind::kUnspecified) {
      f->push_back(absl::StrCat(tag, "k=", common::AttributeKindName(kinds[j])));
    }
    if (link_grammar && !u.lg_pos.empty()) f->push_back(absl::StrCat(tag, "lg=", u.lg_pos));
  }
}

}  // namespace

FeatureSequence FeatureExtractor::TokenFeatures(const std::vector<TokenInfo>& tokens) const {
  const int n = static_cast<int>(tokens.size());
  FeatureSequence seq(n);
  // Context shared by positions: the last preposition-like closed word seen and
  // the first verb of the sentence.
  std::string first_verb;
  for (const TokenInfo& t : tokens) {
    if (t.pos == "v") {
      first_verb = t.lemma;
      break;
    }
  }
  std::vector<common::AttributeKind> kinds(n);
  for (int i = 0; i < n; ++i) kinds[i] = lexicon::Lexicon::Get().KindOf(tokens[i].word);
  std::string last_closed = "^";
  int verbs_before = 0, last_verb = -1;
  for (int i = 0; i < n; ++i) {
    const TokenInfo& t = tokens[i];
    std::vector<std::string>& f = seq[i];
    f.reserve(48);
    AddWordFeatures(t, kinds[i], &f);
    AddWindowFeatures(tokens, kinds, i, use_link_grammar(), &f);
    const absl::string_view prev_pos = i > 0 ? absl::string_view(tokens[i - 1].pos) : "^";
    const absl::string_view next_pos = i + 1 < n ? absl::string_view(tokens[i + 1].pos) : "$";
    f.push_back(absl::StrCat("pp=", prev_pos, t.pos));
    f.push_back(absl::StrCat("pn=", t.pos, next_pos));
    f.push_back(absl::StrCat("ppn=", prev_pos, t.pos, next_pos));
    // Is there a noun later in the phrase before the next closed word (heads
    // come last in English noun phrases)?
    bool noun_follows = false;
    for (int j = i + 1; j < n && tokens[j].pos != "x"; ++j) {
      if (tokens[j].pos == "n") noun_follows = true;
    }
    f.push_back(noun_follows ? "nf=1" : "nf=0");
    f.push_back(absl::StrCat("lc=", last_closed));
    if (!first_verb.empty()) f.push_back(absl::StrCat("v0=", first_verb));
    if (i == 0) f.push_back("first");
    if (i == n - 1) f.push_back("last");
    if (use_link_grammar()) {
      f.push_back("lgp=" + t.lg_pos);
      f.push_back("ll=" + t.link_left);
      f.push_back("lr=" + t.link_right);
    }
    // Clause position: how many verbs precede the token (the first frame's
    // arguments follow one verb; later clauses follow two or more), the
    // distance to the nearest verb on the left and that verb's lemma.
    f.push_back(absl::StrCat("nv=", std::min(verbs_before, 3)));
    if (last_verb >= 0) {
      f.push_back(absl::StrCat("dv=", std::min(i - last_verb, 6)));
      f.push_back(absl::StrCat("lv=", tokens[last_verb].lemma));
    } else {
      f.push_back("dv=none");
    }
    if (t.pos == "x" && t.word != "the" && t.word != "a" && t.word != "an") last_closed = t.word;
    if (t.pos == "v") {
      ++verbs_before;
      last_verb = i;
    }
  }
  return seq;
}

FeatureSequence FeatureExtractor::SentenceFeatures(const std::vector<TokenInfo>& tokens) const {
  std::vector<std::string> f;
  f.push_back("b");
  bool seen_verb = false;
  for (size_t i = 0; i < tokens.size(); ++i) {
    const TokenInfo& t = tokens[i];
    f.push_back("l=" + t.lemma);
    if (i + 1 < tokens.size()) f.push_back("bi=" + t.lemma + "|" + tokens[i + 1].lemma);
    if (t.pos == "v") {
      if (!seen_verb) {
        f.push_back("v0=" + t.lemma);
        if (i + 1 < tokens.size()) f.push_back("v0+=" + t.lemma + "|" + tokens[i + 1].word);
        const std::string lex = wordnet_->LexFile(t.lemma, 'v');
        if (!lex.empty()) f.push_back("v0lex=" + lex);
      }
      seen_verb = true;
      f.push_back("v=" + t.lemma);
    }
    if (t.wn_mask & kWnVerb) {
      const std::string lex = wordnet_->LexFile(t.lemma, 'v');
      if (!lex.empty()) f.push_back("vlex=" + lex);
    }
    if (!t.lexfile.empty()) f.push_back("lex=" + t.lexfile);
  }
  if (!tokens.empty()) f.push_back("first=" + tokens[0].lemma);
  // Prepositions and particles after the first verb, alone and with the verb
  // ("take ... to" is bringing, "take ... from" taking).
  std::string v0;
  for (const TokenInfo& t : tokens) {
    if (t.pos == "v") {
      v0 = t.lemma;
      break;
    }
  }
  static const absl::flat_hash_set<std::string>* kPreps = new absl::flat_hash_set<std::string>{
      "to", "into", "onto", "from", "on", "in", "for", "off", "out", "up", "back", "near",
      "under", "inside", "towards", "toward", "me", "us", "if", "whether", "it", "them"};
  for (const TokenInfo& t : tokens) {
    if (!kPreps->contains(t.word)) continue;
    f.push_back("prep=" + t.word);
    if (!v0.empty()) f.push_back("v0|prep=" + v0 + "|" + t.word);
  }
  return FeatureSequence{std::move(f)};
}

}  // namespace language
