# The runtime stage docker/Dockerfile had before issue 25: libddsc0 is not a Debian 12 package (Cyclone DDS's
# library is in libddsc0debian), and openssl, which row security init starts, was missing. check_runtime_packages.sh
# must refuse it.
FROM debian:12 AS build
COPY scripts/setup /src/scripts/setup
RUN /src/scripts/setup

FROM debian:12 AS runtime
RUN apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      libddsc0 libfastrtps2.9 libprotobuf32 gnuplot-nox iproute2 \
 && rm -rf /var/lib/apt/lists/*
ENTRYPOINT ["row"]
