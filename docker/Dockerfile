# psoloc-server image: Debian bookworm, built with the same install script as CI.
# Not built on the development machines (they have no Docker engine); keep this in
# step with scripts/install-deps.sh by reading the two side by side. The install
# script also brings ROS 1 (for ros/ and its tests); this image ships the server and
# the CLI only, so the ROS node is not configured here (PSOLOC_ROS=OFF).

FROM debian:bookworm AS build
COPY scripts/install-deps.sh /tmp/install-deps.sh
RUN bash /tmp/install-deps.sh && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY . /src
RUN cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DPSOLOC_BUILD_TESTS=OFF -DPSOLOC_BUILD_BENCHMARKS=OFF -DPSOLOC_ROS=OFF \
 && cmake --build build -j"$(nproc)" --target psoloc-server psoloc \
 && cmake --install build --prefix /opt/psoloc

FROM debian:bookworm-slim AS runtime
# Runtime libraries only: the shared objects psoloc-server and psoloc link
# (librsvg2-2 + libcairo2 for psoloc render --png).
RUN apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      libgrpc++1.51 libprotobuf32 libspdlog1.10 libfmt9 libyaml-cpp0.7 libpng16-16 \
      libboost-iostreams1.74.0 librsvg2-2 libcairo2 libssl3 ca-certificates \
 && rm -rf /var/lib/apt/lists/*
COPY --from=build /opt/psoloc /opt/psoloc
ENV PATH=/opt/psoloc/bin:$PATH
RUN useradd --system --home /var/lib/psoloc psoloc && mkdir -p /var/lib/psoloc \
 && chown psoloc /var/lib/psoloc
USER psoloc
VOLUME /var/lib/psoloc
EXPOSE 50051 8080
# Listens on all interfaces inside the container; publish the ports explicitly. 8080 is
# the operator's HTTP port (web view, /metrics, /healthz).
ENTRYPOINT ["psoloc-server", "--listen", "0.0.0.0:50051", "--http", "0.0.0.0:8080", \
            "--data-dir", "/var/lib/psoloc"]
