#include "services/grounding/describe.h"

#include <algorithm>

#include "absl/strings/ascii.h"
#include "absl/strings/str_replace.h"
#include "lexicon/lexicon.h"

namespace grounding {

using common::AnnotatedPhrase;
using common::Attribute;
using common::AttributeKind;
using common::SemanticClass;

namespace {

// A plural-only noun is named as said ("pants", not WordNet's "pant").
std::string LemmaOf(const common::Token& t) {
  return lexicon::Lexicon::Get().OneThingForm(t.lemma.empty() ? t.text : t.lemma);
}

// Index of the token that is the object's head; -1 when none.
int HeadIndex(const AnnotatedPhrase& phrase, const ObjectTerm& term) {
  for (size_t i = 0; i < phrase.tokens.size() && !term.empty(); ++i) {
    const auto& t = phrase.tokens[i];
    if (t.semantic_class == SemanticClass::kObject && NormaliseCompound(LemmaOf(t)) == term.head) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

bool IsPlural(const common::Token& t) {
  return lexicon::Lexicon::Get().Singular(t.text) != t.text && t.text != LemmaOf(t);
}

// Whether the caption whose object head is token `head` is about several
// objects: a plural head or a count/collective word before it. "A pair of
// pants" is one thing: its count word before a plural-only noun counts nothing.
bool IsGroup(const AnnotatedPhrase& phrase, int head) {
  const lexicon::Lexicon& lex = lexicon::Lexicon::Get();
  const std::string& noun = phrase.tokens[head].text;
  if (IsPlural(phrase.tokens[head])) return true;
  // The word that counts one of a plural-only noun: "a pair of pants".
  const std::string count_word = lex.CountWordOf(noun);
  for (int i = 0; i < head; ++i) {
    const std::string w = absl::AsciiStrToLower(phrase.tokens[i].text);
    if (lex.IsGroupWord(w) && w != count_word) return true;
  }
  return false;
}

// Known-kind attributes, deduplicated by canonical key, `folded` skipped.
std::vector<Attribute> KnownKinds(std::vector<Attribute> attributes, const std::string& folded) {
  std::vector<Attribute> out;
  std::vector<std::string> keys;
  for (Attribute& a : attributes) {
    if (!folded.empty() && a.text == folded) continue;
    a.kind = KindOf(a);
    if (a.kind == AttributeKind::kUnspecified) continue;
    std::string key = AttributeSetKey({a});
    if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
    keys.push_back(std::move(key));
    out.push_back(std::move(a));
  }
  return out;
}

// The known-kind words right before token `index`: "silver" in "a silver backpack".
std::vector<Attribute> AttributesBefore(const AnnotatedPhrase& phrase, int index) {
  std::vector<Attribute> before;
  for (int j = index; j-- > 0;) {
    Attribute a{phrase.tokens[j].text, AttributeKind::kUnspecified};
    if (KindOf(a) == AttributeKind::kUnspecified) break;
    before.insert(before.begin(), a);
  }
  return KnownKinds(std::move(before), "");
}

// "orange on plate" with orange labelled an attribute and plate the object: an
// attribute-labelled content word right before a spatial word that comes
// before the labelled head is what the caption is about; the head is its
// landmark. -1 when none.
int ThingBeforeLandmark(const AnnotatedPhrase& phrase, int head) {
  const lexicon::Lexicon& lex = lexicon::Lexicon::Get();
  for (int i = 1; i < head; ++i) {
    const auto& t = phrase.tokens[i - 1];
    if (!lex.IsSpatialWord(phrase.tokens[i].text) || t.semantic_class != SemanticClass::kAttribute ||
        lex.IsFunctionWord(t.text) ||
        lex.IsSpatialWord(t.text) || lex.IsGroupWord(t.text) || t.pos == "v" || t.pos == "r") {
      continue;
    }
    return i - 1;
  }
  return -1;
}

// "a bowl of soup", "a glass of water": what the object holds, right after
// "of", names its type as "soup bowl" and "water glass" do. -1 when none: a
// landmark ("window of a building"), a word of an attribute kind or a group
// word ("a pile of") is not a type.
int ContentsAfterOf(const AnnotatedPhrase& phrase, int head) {
  const lexicon::Lexicon& lex = lexicon::Lexicon::Get();
  size_t j = static_cast<size_t>(head) + 1;
  if (head < 0 || j >= phrase.tokens.size() || phrase.tokens[j].text != "of") return -1;
  if (++j < phrase.tokens.size() && lex.IsDeterminer(phrase.tokens[j].text)) ++j;
  if (j >= phrase.tokens.size()) return -1;
  const auto& t = phrase.tokens[j];
  const bool named = t.semantic_class == SemanticClass::kAttribute || t.semantic_class == SemanticClass::kObject;
  if (!named || t.pos == "v" || lex.IsFunctionWord(t.text) || lex.IsGroupWord(t.text) ||
      KindOf({t.text, AttributeKind::kUnspecified}) != AttributeKind::kUnspecified) {
    return -1;
  }
  return static_cast<int>(j);
}

// Whether token `i` ends a noun phrase that follows a verb ("reading the
// newspaper", "holding a black cup"), not a spatial word ("on the table").
bool ObjectOfVerb(const AnnotatedPhrase& phrase, size_t i) {
  const lexicon::Lexicon& lex = lexicon::Lexicon::Get();
  for (size_t j = i; j-- > 0;) {
    const auto& t = phrase.tokens[j];
    if (lex.IsSpatialWord(t.text)) return false;
    if (t.pos == "v") return true;
    const bool in_phrase = lex.IsDeterminer(t.text) ||
                           KindOf({t.text, AttributeKind::kUnspecified}) != AttributeKind::kUnspecified;
    if (!in_phrase) return false;
  }
  return false;
}

}  // namespace

std::vector<Attribute> ObjectAttributes(const AnnotatedPhrase& phrase) {
  const int head = HeadIndex(phrase, ObjectOf(phrase));
  std::vector<Attribute> out;
  std::vector<bool> used(phrase.tokens.size(), false);
  for (const Attribute& a : phrase.attributes) {
    // Find the attribute's first word among the unused attribute-class tokens.
    const std::vector<std::string> words = AttributeWords(a.text);
    int pos = -1;
    for (size_t i = 0; i < phrase.tokens.size() && pos < 0; ++i) {
      if (used[i]) continue;
      const std::vector<std::string> tw = AttributeWords(phrase.tokens[i].text);
      if (!tw.empty() && !words.empty() && tw[0] == words[0]) pos = static_cast<int>(i);
    }
    // After the head, an attribute followed by another noun describes that noun:
    // a landmark ("a cup on a wooden table") or a part or feature ("a white
    // chair with black legs", "a train with red lights").
    // Likewise one after another noun: "a taxi with its headlights on".
    bool other_noun_attribute = false;
    auto is_noun = [&](size_t j) {
      const auto& t = phrase.tokens[j];
      return t.semantic_class == SemanticClass::kSpatialLandmark ||
             t.semantic_class == SemanticClass::kObject ||
             (t.semantic_class == SemanticClass::kAttribute && t.pos == "n" &&
              KindOf({t.text, AttributeKind::kUnspecified}) == AttributeKind::kUnspecified);
    };
    // And one after a determiner that follows the head opens another noun
    // phrase: "the table has a white cloth".
    if (pos >= 0) {
      used[pos] = true;
      for (size_t j = head + 1; head >= 0 && pos > head && j < phrase.tokens.size(); ++j) {
        if ((j != static_cast<size_t>(pos) && is_noun(j)) ||
            (j < static_cast<size_t>(pos) && lexicon::Lexicon::Get().IsDeterminer(phrase.tokens[j].text))) {
          other_noun_attribute = true;
          break;
        }
      }
    }
    if (!other_noun_attribute) out.push_back(a);
  }
  return out;
}

ObjectDescription DescribeObject(const AnnotatedPhrase& phrase, const Lexicon& lexicon) {
  ObjectDescription d;
  d.object = ObjectOf(phrase);
  const int head = HeadIndex(phrase, d.object);
  if (const int thing = ThingBeforeLandmark(phrase, head); thing >= 0) {
    d.object = ObjectTerm{NormaliseCompound(LemmaOf(phrase.tokens[thing])), ""};
    d.attributes = AttributesBefore(phrase, thing);
    d.group = IsPlural(phrase.tokens[thing]);
    return d;
  }
  std::string folded;
  if (const int contents = ContentsAfterOf(phrase, head); contents >= 0 && d.object.modifier.empty()) {
    d.object.modifier = NormaliseCompound(LemmaOf(phrase.tokens[contents]));
  } else if (head > 0 && d.object.modifier.empty()) {
    const auto& m = phrase.tokens[head - 1];
    const std::string mod = NormaliseCompound(LemmaOf(m));
    // A modifier of a known attribute kind stays an attribute ("plastic bag",
    // "straw hat" are WordNet compounds, but plastic and straw are materials); a
    // noun of no kind, or a compound the lexicon knows, names the object's type.
    if (m.semantic_class == SemanticClass::kAttribute &&
        KindOf({m.text, AttributeKind::kUnspecified}) == AttributeKind::kUnspecified &&
        !lexicon::Lexicon::Get().IsPositionWord(absl::AsciiStrToLower(m.text)) &&
        (m.pos == "n" || lexicon.KnowsCompound(mod + "_" + d.object.head))) {
      d.object.modifier = NormaliseCompound(m.text);
      folded = m.text;
    }
  }
  std::vector<Attribute> attributes = ObjectAttributes(phrase);
  // Attribute words the labeller took for part of the object's name ("wicker basket").
  for (int i = 0; i < head; ++i) {
    const auto& t = phrase.tokens[i];
    if (t.semantic_class != SemanticClass::kObject) continue;
    Attribute a{t.text, AttributeKind::kUnspecified};
    if (KindOf(a) != AttributeKind::kUnspecified) attributes.push_back(a);
  }
  d.attributes = KnownKinds(std::move(attributes), folded);
  if (!d.object.modifier.empty()) {
    d.attributes.insert(d.attributes.begin(),
                        {absl::StrReplaceAll(d.object.modifier, {{"_", " "}}), AttributeKind::kType});
  }
  if (head >= 0) d.group = IsGroup(phrase, head);
  return d;
}

ObjectDescription DescribeMention(const AnnotatedPhrase& phrase, const ObjectTerm& object,
                                  const Lexicon& lexicon) {
  ObjectDescription d;
  for (size_t i = 0; i < phrase.tokens.size(); ++i) {
    const auto& t = phrase.tokens[i];
    // A landmark is where something else is, not a description of it: "a shoe
    // on a table" does not show the robot a table it could go to. What a verb
    // acts on is shown, though the labeller took it for a landmark: "a woman
    // reading the newspaper".
    if (t.pos == "v" || t.pos == "r" || lexicon::Lexicon::Get().IsFunctionWord(t.text) ||
        (t.semantic_class == SemanticClass::kSpatialLandmark && !ObjectOfVerb(phrase, i))) {
      continue;
    }
    // Nor is a noun that names the type of the next one ("table lamp").
    if (i + 1 < phrase.tokens.size() && phrase.tokens[i + 1].semantic_class == SemanticClass::kObject) {
      continue;
    }
    ObjectTerm term;
    term.head = NormaliseCompound(LemmaOf(t));
    if (!NamesObject(object, term, lexicon)) continue;
    d.object = term;
    d.mention = true;
    d.group = IsPlural(t);
    // Known-kind words right before it: "silver" in "wearing a silver backpack".
    d.attributes = AttributesBefore(phrase, static_cast<int>(i));
    return d;
  }
  return d;
}

AnnotatedPhrase ArgumentForGrounding(const AnnotatedPhrase& argument) {
  bool has_object = false, has_landmark = false;
  for (const auto& t : argument.tokens) {
    has_object |= t.semantic_class == SemanticClass::kObject;
    has_landmark |= t.semantic_class == SemanticClass::kSpatialLandmark;
  }
  if (has_object || !has_landmark) return argument;
  AnnotatedPhrase p = argument;
  // The first landmark run is the object; its known attribute words are attributes.
  p.object_head.clear();
  bool in_run = false, run_done = false;
  for (auto& t : p.tokens) {
    if (t.semantic_class != SemanticClass::kSpatialLandmark) {
      run_done |= in_run;
      continue;
    }
    if (run_done) continue;
    in_run = true;
    Attribute a{t.text, AttributeKind::kUnspecified};
    if (KindOf(a) != AttributeKind::kUnspecified) {
      t.semantic_class = SemanticClass::kAttribute;
      bool seen = false;
      for (const Attribute& b : p.attributes) seen |= AttributeSetKey({b}) == AttributeSetKey({a});
      if (!seen) p.attributes.push_back({t.text, KindOf(a)});
    } else {
      t.semantic_class = SemanticClass::kObject;
      p.object_head = LemmaOf(t);
    }
  }
  p.landmark.clear();
  auto& obj = p.class_vectors[static_cast<int>(SemanticClass::kObject)];
  auto& lm = p.class_vectors[static_cast<int>(SemanticClass::kSpatialLandmark)];
  if (obj.empty()) obj.assign(lm.size(), 0.0f);
  if (obj.size() == lm.size()) {
    for (size_t i = 0; i < lm.size(); ++i) obj[i] += lm[i];
    lm.clear();
  }
  return p;
}

ObjectTerm ArgumentObject(const AnnotatedPhrase& argument) {
  ObjectTerm term = ObjectOf(argument);
  if (!term.empty()) return term;
  for (auto it = argument.tokens.rbegin(); it != argument.tokens.rend(); ++it) {
    if (it->pos == "n" && it->semantic_class != SemanticClass::kSpatialLandmark) {
      term.head = NormaliseCompound(LemmaOf(*it));
      return term;
    }
  }
  // "an olive": a determiner and one word, whatever the labeller thought of it
  // ("the red one" names no object: "one" stands for it).
  std::vector<const common::Token*> content;
  for (const auto& t : argument.tokens) {
    if (t.text == "one" || t.text == "ones") return term;
    if (!lexicon::Lexicon::Get().IsFunctionWord(t.text) && t.text != "to" && t.text != "for") {
      content.push_back(&t);
    }
  }
  if (content.size() == 1 && content[0] != &argument.tokens.front()) {
    term.head = NormaliseCompound(LemmaOf(*content[0]));
  }
  return term;
}

}  // namespace grounding
