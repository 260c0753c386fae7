// ttr-dialogue: the dialogue service as its own process. It reads answer words
// by meaning with the language service's word vectors (soft_match.h), as it does
// inside ttr-stack, so both topologies read a reply alike.
#include "absl/flags/flag.h"
#include "common/server_flags.h"
#include "services/dialogue/service_factory.h"
#include "services/language/embeddings.h"
#include "spdlog/spdlog.h"

ABSL_FLAG(std::string, dialogue_vectors, "",
          "The language service's word vectors (GloVe text), to match answer words the captions "
          "lack by meaning; \"\" = $TTR_LANGUAGE_MODELS_DIR/vectors.txt, else "
          "build/models/vectors.txt; \"none\" = exact words and the lexicon only. "
          "Env: TTR_DIALOGUE_VECTORS");

int main(int argc, char** argv) {
  common::ServerOptions options = common::InitServerProcess(
      argc, argv, "dialogue", "ttr-dialogue --address=HOST:PORT: questions and answers");
  auto vectors = language::LoadServiceVectors(absl::GetFlag(FLAGS_dialogue_vectors),
                                              "dialogue_vectors");
  if (!vectors.ok()) {
    spdlog::critical("{}", vectors.status().ToString());
    return 1;
  }
  if (*vectors != nullptr) {
    spdlog::info("dialogue: {} word vectors of dimension {}", (*vectors)->size(),
                 (*vectors)->dimension());
  }
  auto service = dialogue::NewServiceFromFlags(vectors->get());
  if (!service.ok()) {
    spdlog::critical("{}", service.status().ToString());
    return 1;
  }
  auto server = common::GrpcServer::Start(options, {service->get()}, {"ttr.v1.DialogueService"});
  if (!server.ok()) {
    spdlog::critical("{}", server.status().ToString());
    return 1;
  }
  spdlog::info("ttr.v1.DialogueService listening on {}", (*server)->bound_address());
  return common::ServeUntilSignal(**server);
}
