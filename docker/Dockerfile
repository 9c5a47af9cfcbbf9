# row in a container: built with the project's own set-up script, on the same Debian 12 as the development machine.
#   docker build -f docker/Dockerfile -t row .
# Stage 1 builds with every package of scripts/setup; stage 2 installs only `scripts/setup --runtime` (the packages of
# row's shared libraries and of the programs it starts) and carries the binary. tests/docker checks both lists.
FROM debian:12 AS build
COPY scripts/setup /src/scripts/setup
RUN /src/scripts/setup
COPY . /src
RUN cmake -S /src -B /build -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF \
 && cmake --build /build -j "$(nproc)" --target row

FROM debian:12 AS runtime
COPY scripts/setup /src/scripts/setup
RUN apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $(/src/scripts/setup --runtime) \
 && rm -rf /var/lib/apt/lists/* /src
COPY --from=build /build/bin/row /usr/local/bin/row
COPY scenarios /usr/share/row/scenarios
COPY config /usr/share/row/config
COPY docker/scenario.textproto /usr/share/row/docker-scenario.textproto
ENTRYPOINT ["row"]
