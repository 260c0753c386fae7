// ttr-train-language: trains the three language CRFs (semantic classes, task
// type, argument spans) from the project's corpora and writes them to
// --out_dir as classes.crf, task.crf, args.crf (with --link_grammar:
// classes-lg.crf, ...). Deterministic: the same data gives the same files.
#include <chrono>
#include <iostream>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/strings/str_cat.h"
#include "common/jsonl_reader.h"
#include "services/language/corpus.h"
#include "lexicon/wordnet.h"

ABSL_FLAG(std::string, phrases, "data/language/phrases.jsonl", "Labelled phrases (JSONL).");
ABSL_FLAG(std::string, instructions, "data/language/instructions.jsonl",
          "Instructions with task and BIO tags (JSONL).");
ABSL_FLAG(std::string, out_dir, "build/models", "Where the .crf files go.");
ABSL_FLAG(bool, link_grammar, false, "Train with link-grammar parse features (-lg files).");

namespace {

int Fail(const absl::Status& s) {
  std::cerr << "ttr-train-language: " << s << "\n";
  return 1;
}

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  absl::ParseCommandLine(argc, argv);
  auto phrases = common::ReadJsonlItems(absl::GetFlag(FLAGS_phrases), &language::PhraseFromJson, &std::cerr);
  if (!phrases.ok()) return Fail(phrases.status());
  auto instructions =
      common::ReadJsonlItems(absl::GetFlag(FLAGS_instructions),
                                             &language::InstructionFromJson, &std::cerr);
  if (!instructions.ok()) return Fail(instructions.status());
  auto wordnet = lexicon::WordNet::Open();
  if (!wordnet.ok()) return Fail(wordnet.status());
  const bool lg = absl::GetFlag(FLAGS_link_grammar);
  auto fx = language::FeatureExtractor::Create(wordnet->get(), lg);
  if (!fx.ok()) return Fail(fx.status());
  const std::string dir = absl::GetFlag(FLAGS_out_dir);
  const std::string suffix = lg ? "-lg.crf" : ".crf";
  struct Job {
    const char* name;
    std::function<absl::StatusOr<language::CrfModel>()> train;
  };
  const Job jobs[] = {
      {"classes", [&] { return language::TrainClassModel(**fx, *phrases); }},
      {"task", [&] { return language::TrainTaskModel(**fx, *instructions); }},
      {"args", [&] { return language::TrainArgModel(**fx, *instructions); }},
  };
  for (const Job& job : jobs) {
    const auto start = std::chrono::steady_clock::now();
    absl::StatusOr<language::CrfModel> model = job.train();
    if (!model.ok()) return Fail(model.status());
    const std::string path = absl::StrCat(dir, "/", job.name, suffix);
    if (absl::Status s = model->Save(path); !s.ok()) return Fail(s);
    std::cout << "trained " << path << ": " << model->num_labels() << " labels, "
              << model->num_features() << " features, " << Seconds(start) << " s\n";
  }
  std::cout << "from " << phrases->size() << " phrases and " << instructions->size()
            << " instructions\n";
  return 0;
}
