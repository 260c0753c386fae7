# Multi-stage image for every ttr server. Build once, pick the service at run time:
#   docker build -t ttr .
#   docker run -e TTR_SERVER=session -p 50051:50051 ttr
# ARG SERVICE sets the default (stack = all five in one process).
FROM debian:bookworm AS build
WORKDIR /src
COPY scripts/packages.txt scripts/packages.txt
RUN apt-get update -q && \
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
      $(grep -v '^#' scripts/packages.txt) npm && rm -rf /var/lib/apt/lists/*
COPY . .
RUN scripts/setup.sh

FROM debian:bookworm-slim AS runtime
ARG SERVICE=stack
RUN apt-get update -q && \
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
      libgrpc++1.51 libprotobuf32 libspdlog1.10 libopencv-dnn406 libopencv-imgcodecs406 \
      libhiredis0.14 libjemalloc2 liblink-grammar5 link-grammar-dictionaries-en wordnet-base ca-certificates && \
    rm -rf /var/lib/apt/lists/* && useradd --system --uid 10001 --home /opt/ttr ttr
COPY --from=build /src/build/bin/ /opt/ttr/bin/
COPY --from=build /src/build/models/ /opt/ttr/models/
COPY --from=build /src/data/ /opt/ttr/data/
COPY deploy/entrypoint.sh /opt/ttr/entrypoint.sh
WORKDIR /opt/ttr
USER ttr
ENV TTR_SERVER=${SERVICE} TTR_ADDRESS=0.0.0.0:50051
EXPOSE 50051
ENTRYPOINT ["/opt/ttr/entrypoint.sh"]
