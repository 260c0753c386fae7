// ttr-build-vectors: builds the default word vectors (GloVe text format) from
// the WordNet 3.0 database files that Debian ships, deterministically.
//
// Each synset s gets a pseudo-random Gaussian direction R(s) seeded by a hash
// of its id (splitmix64 over FNV-1a; no std:: distributions, so the output is
// the same everywhere). A word's vector is the weighted sum, over its senses,
// of R(synset) plus its hypernyms (and, for adjectives, the similar-to head)
// at weights decaying by --hypernym_decay per level, plus a small lexicographer-file term, normalised to unit
// length. Words sharing a synset (sofa/couch, grey/gray) get near-identical
// vectors, words sharing close hypernyms (cup/mug: container) are close, and
// unrelated words are near-orthogonal. Senses are weighted by rank and by a
// household-domain prior on the lexicographer file (artifacts, food and objects
// count more than persons or quantities: the robot talks about things).
//
//   ttr-build-vectors --wordnet_dir /usr/share/wordnet --out build/models/vectors.txt
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/strings/str_cat.h"

ABSL_FLAG(std::string, wordnet_dir, "/usr/share/wordnet", "WordNet 3.0 dict directory.");
ABSL_FLAG(std::string, out, "build/models/vectors.txt", "Output file (GloVe text format).");
ABSL_FLAG(int, dim, 100, "Vector dimension.");
ABSL_FLAG(int, hypernym_depth, 3, "Hypernym levels above each sense.");
ABSL_FLAG(double, hypernym_decay, 0.6, "Weight ratio from one hypernym level to the next.");
ABSL_FLAG(double, lexfile_weight, 0.25, "Weight of the lexicographer-file direction.");
ABSL_FLAG(bool, multiword, true, "Also write multi-word lemmas with tagged senses (trash_can).");

namespace {

struct Synset {
  int lexfile = 0;
  std::vector<std::string> words;
  std::vector<std::string> up;  // Hypernym / instance / similar-to synset keys.
};

// key = pos char + offset, e.g. "n03147509" (satellites use 'a').
using SynsetTable = std::unordered_map<std::string, Synset>;

char KeyPos(const std::string& p) { return p == "s" ? 'a' : p[0]; }

bool ReadData(const std::string& path, char pos, SynsetTable* table) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == ' ') continue;
    std::istringstream ss(line);
    std::string offset, lexfile, type, wcount_hex;
    ss >> offset >> lexfile >> type >> wcount_hex;
    Synset s;
    s.lexfile = std::stoi(lexfile);
    const int wcount = static_cast<int>(std::stoul(wcount_hex, nullptr, 16));
    for (int i = 0; i < wcount; ++i) {
      std::string w, lexid;
      ss >> w >> lexid;
      const size_t paren = w.find('(');  // Adjective markers "(a)", "(p)".
      if (paren != std::string::npos) w = w.substr(0, paren);
      for (char& c : w) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      s.words.push_back(w);
    }
    int pcount = 0;
    ss >> pcount;
    for (int i = 0; i < pcount; ++i) {
      std::string sym, off, ppos, st;
      ss >> sym >> off >> ppos >> st;
      if (sym == "@" || sym == "@i" || (pos == 'a' && sym == "&")) {
        s.up.push_back(std::string(1, KeyPos(ppos)) + off);
      }
    }
    (*table)[std::string(1, pos) + offset] = std::move(s);
  }
  return true;
}

struct IndexEntry {
  char pos;
  std::vector<std::string> senses;  // Synset keys in sense order.
  int tagged = 0;
};

bool ReadIndex(const std::string& path, char pos,
               std::map<std::string, std::vector<IndexEntry>>* index) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == ' ') continue;
    std::istringstream ss(line);
    std::string lemma, p;
    int synset_cnt = 0, p_cnt = 0, sense_cnt = 0;
    IndexEntry e;
    e.pos = pos;
    ss >> lemma >> p >> synset_cnt >> p_cnt;
    for (int i = 0; i < p_cnt; ++i) {
      std::string sym;
      ss >> sym;
    }
    ss >> sense_cnt >> e.tagged;
    for (int i = 0; i < synset_cnt; ++i) {
      std::string off;
      ss >> off;
      e.senses.push_back(std::string(1, pos) + off);
    }
    (*index)[lemma].push_back(std::move(e));
  }
  return true;
}

uint64_t Fnv1a(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

uint64_t SplitMix(uint64_t* state) {
  uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Deterministic standard-normal vector for `key` (Box-Muller).
void AddDirection(const std::string& key, double weight, std::vector<double>* v) {
  uint64_t state = Fnv1a(key);
  const size_t d = v->size();
  for (size_t i = 0; i < d; i += 2) {
    const double u1 = (static_cast<double>(SplitMix(&state) >> 11) + 0.5) / 9007199254740992.0;
    const double u2 = static_cast<double>(SplitMix(&state) >> 11) / 9007199254740992.0;
    const double r = std::sqrt(-2.0 * std::log(u1));
    (*v)[i] += weight * r * std::cos(2 * M_PI * u2);
    if (i + 1 < d) (*v)[i + 1] += weight * r * std::sin(2 * M_PI * u2);
  }
}

// Household-domain prior per lexicographer file (wndb(5) numbering).
double LexPrior(int lexfile) {
  switch (lexfile) {
    case 6: return 3.0;   // noun.artifact
    case 13: return 2.0;  // noun.food
    case 17: return 1.5;  // noun.object
    case 27: return 1.2;  // noun.substance
    case 20: return 1.0;  // noun.plant
    case 15: return 1.0;  // noun.location
    case 0: return 1.5;   // adj.all
    case 18: return 0.4;  // noun.person
    case 8: return 0.4;   // noun.body
    case 23: return 0.4;  // noun.quantity
    case 14: return 0.6;  // noun.group
    default: return 1.0;
  }
}

}  // namespace

int main(int argc, char** argv) {
  absl::ParseCommandLine(argc, argv);
  const std::string dir = absl::GetFlag(FLAGS_wordnet_dir);
  const int dim = absl::GetFlag(FLAGS_dim);
  const int depth = absl::GetFlag(FLAGS_hypernym_depth);
  if (dim <= 0 || dim > 2000) {
    std::cerr << "ttr-build-vectors: --dim must be in 1..2000\n";
    return 2;
  }
  SynsetTable synsets;
  std::map<std::string, std::vector<IndexEntry>> index;
  const std::pair<const char*, char> kFiles[] = {
      {"noun", 'n'}, {"verb", 'v'}, {"adj", 'a'}, {"adv", 'r'}};
  for (const auto& [name, pos] : kFiles) {
    if (!ReadData(absl::StrCat(dir, "/data.", name), pos, &synsets) ||
        !ReadIndex(absl::StrCat(dir, "/index.", name), pos, &index)) {
      std::cerr << "ttr-build-vectors: cannot read WordNet files in " << dir << "\n";
      return 1;
    }
  }
  std::ofstream out(absl::GetFlag(FLAGS_out));
  if (!out) {
    std::cerr << "ttr-build-vectors: cannot write " << absl::GetFlag(FLAGS_out) << "\n";
    return 1;
  }
  const double decay = absl::GetFlag(FLAGS_hypernym_decay);
  const double lexfile_weight = absl::GetFlag(FLAGS_lexfile_weight);
  int written = 0;
  std::vector<double> v(dim);
  char buf[32];
  for (const auto& [lemma, entries] : index) {  // std::map: sorted, deterministic.
    const bool multi = lemma.find('_') != std::string::npos;
    if (multi) {
      int tagged = 0;
      for (const IndexEntry& e : entries) tagged += e.tagged;
      if (!absl::GetFlag(FLAGS_multiword) || tagged == 0) continue;
    }
    std::fill(v.begin(), v.end(), 0.0);
    for (const IndexEntry& e : entries) {
      const double pos_weight = (e.pos == 'n' || e.pos == 'a') ? 1.0 : 0.6;
      for (size_t rank = 0; rank < e.senses.size(); ++rank) {
        auto it = synsets.find(e.senses[rank]);
        if (it == synsets.end()) continue;
        const double w = pos_weight * LexPrior(it->second.lexfile) / (1.0 + rank);
        AddDirection("L" + std::to_string(it->second.lexfile), lexfile_weight * w, &v);
        // Breadth-first up the hierarchy; each level's weight is shared by its synsets.
        std::vector<std::string> level = {e.senses[rank]};
        double level_weight = 1.0;
        for (int l = 0; l <= depth && !level.empty(); ++l, level_weight *= decay) {
          const double share = w * level_weight / std::sqrt(static_cast<double>(level.size()));
          std::vector<std::string> next;
          for (const std::string& key : level) {
            AddDirection(key, share, &v);
            auto s = synsets.find(key);
            if (s == synsets.end()) continue;
            next.insert(next.end(), s->second.up.begin(), s->second.up.end());
          }
          level = std::move(next);
        }
      }
    }
    double norm = 0;
    for (double x : v) norm += x * x;
    if (norm <= 0) continue;
    norm = std::sqrt(norm);
    out << lemma;
    for (double x : v) {
      std::snprintf(buf, sizeof(buf), " %.4f", x / norm);
      out << buf;
    }
    out << '\n';
    ++written;
  }
  out.close();
  if (!out) {
    std::cerr << "ttr-build-vectors: write error\n";
    return 1;
  }
  std::cout << "wrote " << written << " vectors of dimension " << dim << " to "
            << absl::GetFlag(FLAGS_out) << "\n";
  return 0;
}
