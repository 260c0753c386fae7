#include "tools/language/grammar_baseline.h"

#include <map>

namespace language {
namespace {

bool HasLinkFromLeft(const std::vector<TokenInfo>& tokens, int i, const char* label) {
  for (const auto& [l, other] : tokens[i].links) {
    if (l == label && other >= 0 && other < i) return true;
  }
  return false;
}

bool HasLinkToRight(const std::vector<TokenInfo>& tokens, int i, const char* label) {
  for (const auto& [l, other] : tokens[i].links) {
    if (l == label && other > i) return true;
  }
  return false;
}

bool IsNoun(const TokenInfo& t) {
  if (t.lg_pos == "null" || t.lg_pos.empty()) return t.pos == "n";
  return t.lg_pos[0] == 'n' || t.lg_pos == "s" || t.lg_pos == "p" || t.lg_pos[0] == 'g';
}

bool IsPreposition(const TokenInfo& t) {
  static const char* const kPreps[] = {"on",      "in",    "at",     "from",   "to",    "into",
                                       "onto",    "under", "near",   "behind", "beside", "of",
                                       "inside",  "over",  "above",  "below",  "next",   "by",
                                       "between", "with",  "toward", "towards", "out", "off",
                                       "around",  "against", "beneath", "underneath", "through"};
  for (const char* p : kPreps) {
    if (t.word == p) return true;
  }
  return false;
}

}  // namespace

std::vector<std::string> GrammarClasses(const std::vector<TokenInfo>& tokens) {
  const int n = static_cast<int>(tokens.size());
  std::vector<std::string> out(n, "other");
  bool after_preposition = false;
  for (int i = 0; i < n; ++i) {
    const TokenInfo& t = tokens[i];
    if (IsPreposition(t)) {
      after_preposition = true;
      continue;
    }
    const bool adjective = (!t.lg_pos.empty() && t.lg_pos[0] == 'a') ||
                           HasLinkToRight(tokens, i, "A") || HasLinkToRight(tokens, i, "AN");
    if (adjective) {
      out[i] = "attribute";
    } else if (IsNoun(t)) {
      out[i] = (after_preposition || HasLinkFromLeft(tokens, i, "J")) ? "spatial_landmark"
                                                                      : "object";
    }
  }
  return out;
}

GrammarInstruction GrammarParse(const std::vector<TokenInfo>& tokens) {
  static const auto* kVerbs = new std::map<std::string, std::string>{
      {"bring", "bringing"},     {"fetch", "bringing"},     {"get", "bringing"},
      {"carry", "bringing"},     {"deliver", "bringing"},   {"hand", "bringing"},
      {"give", "bringing"},      {"take", "taking"},        {"grab", "taking"},
      {"pick", "taking"},        {"collect", "taking"},     {"remove", "taking"},
      {"put", "placing"},        {"place", "placing"},      {"leave", "placing"},
      {"set", "placing"},        {"drop", "placing"},       {"find", "searching"},
      {"search", "searching"},   {"look", "searching"},     {"locate", "searching"},
      {"go", "motion"},          {"move", "motion"},        {"walk", "motion"},
      {"come", "motion"},        {"drive", "motion"},       {"navigate", "motion"},
      {"turn", "change_state"},  {"switch", "change_state"}, {"open", "change_state"},
      {"close", "change_state"}, {"check", "check_state"},  {"see", "check_state"},
      {"verify", "check_state"}, {"inspect", "check_state"}, {"control", "check_state"}};
  GrammarInstruction out;
  const int n = static_cast<int>(tokens.size());
  out.tags.assign(n, "O");
  int verb = -1;
  for (int i = 0; i < n; ++i) {
    auto it = kVerbs->find(tokens[i].lemma);
    const bool parsed_verb = !tokens[i].lg_pos.empty() && tokens[i].lg_pos[0] == 'v';
    if (it != kVerbs->end() && (parsed_verb || tokens[i].pos == "v" || verb < 0)) {
      verb = i;
      out.task = it->second;
      break;
    }
  }
  if (verb < 0) return out;
  const std::string& task = out.task;
  // Object: the words after the verb up to the first preposition.
  int i = verb + 1;
  if (i < n && (tokens[i].word == "me" || tokens[i].word == "us") && task == "bringing") {
    out.tags[i] = "B-beneficiary";
    ++i;
  }
  while (i < n && (tokens[i].word == "up" || tokens[i].word == "for" || tokens[i].word == "on" ||
                   tokens[i].word == "off") &&
         task != "motion") {
    ++i;  // Particles: "pick up", "look for", "turn on".
  }
  const bool has_object = task != "motion";
  bool first = true;
  for (; i < n && has_object && !IsPreposition(tokens[i]) && tokens[i].word != "and" &&
         tokens[i].word != "please" && tokens[i].word != ".";
       ++i) {
    out.tags[i] = std::string(first ? "B-" : "I-") + (task == "change_state" ? "device" : "object");
    first = false;
  }
  // Prepositional phrases: one span each up to the next preposition.
  while (i < n) {
    if (!IsPreposition(tokens[i])) {
      ++i;
      continue;
    }
    const std::string& p = tokens[i].word;
    std::string role;
    if (p == "from" || p == "out" || p == "off") {
      role = "source";
    } else if (task == "searching") {
      role = "area";
    } else if (task == "bringing" && (p == "to" || p == "for") &&
               i + 1 < n && (tokens[i + 1].word == "me" || tokens[i + 1].word == "us")) {
      role = "beneficiary";
    } else if (task == "taking" || task == "check_state" || task == "change_state") {
      role = task == "taking" ? "source" : "";
    } else {
      role = "goal";
    }
    if (role.empty()) {
      ++i;
      continue;
    }
    int j = i;
    out.tags[j++] = "B-" + role;
    while (j < n && !(IsPreposition(tokens[j]) && tokens[j].word != "of") &&
           tokens[j].word != "and" && tokens[j].word != "please" && tokens[j].word != ".") {
      out.tags[j++] = "I-" + role;
    }
    i = j;
  }
  return out;
}

}  // namespace language
