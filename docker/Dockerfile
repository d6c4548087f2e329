# BADGR stack on Debian 12 (bookworm). Uses only scripts/install and scripts/build, the same scripts that
# the Makefile and CI run, so CI proves this recipe.
FROM debian:bookworm

ENV DEBIAN_FRONTEND=noninteractive LANG=C.UTF-8
RUN apt-get update -qq && apt-get install -y -qq --no-install-recommends \
      ca-certificates git make sudo python3 python3-venv && rm -rf /var/lib/apt/lists/*

WORKDIR /badgr
COPY . /badgr
RUN scripts/install && scripts/build && rm -rf /var/lib/apt/lists/*

# Bags, datasets and runs go to the data volume.
VOLUME ["/data"]
ENV BADGR_DATA=/data MUJOCO_GL=egl
ENTRYPOINT ["/badgr/docker/entrypoint.sh"]
CMD ["bash"]
