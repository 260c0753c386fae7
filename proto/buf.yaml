# buf (scripts/models/40-buf.sh) checks the contracts in this directory, the module
# root that protoc also uses (-I proto, proto/CMakeLists.txt; imports read
# "ttr/v1/common.proto"). tests/proto/buf_test.sh runs `buf lint` and `buf breaking`
# in ctest; docs/operations.md "Contract checks" says how.
version: v2
lint:
  use:
    - STANDARD
  ignore:
    # Verbatim copies of the standard gRPC health and reflection contracts (client
    # side only). Their names are upstream's (service Health, enum UNKNOWN, ...);
    # renaming them would stop them matching every gRPC server.
    - grpc
  ignore_only:
    # SessionService.GetSession returns SessionInfo, not GetSessionResponse: the name
    # is public (robot clients, ttr-client, the Python client and ListSessions use the
    # same message), and renaming it breaks every generated client. New RPCs follow
    # the rule; only this file is excused.
    RPC_RESPONSE_STANDARD_NAME:
      - ttr/v1/session.proto
breaking:
  # FILE: generated-code compatibility (C++ and Python clients are generated from
  # these files), which includes the wire and JSON rules. A breaking change needs a
  # new package (ttr.v2) next to ttr.v1.
  use:
    - FILE
  # Nothing is excluded. The internal services' contracts (captioning, language,
  # grounding, dialogue) stay under the rules because a rolling deploy runs old and
  # new tiers side by side; StoredSession (session.proto, internal to the session
  # service) stays because Redis keeps it across deploys, so an old replica must
  # read what a new one wrote.
