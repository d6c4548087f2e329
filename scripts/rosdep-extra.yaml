# rosdep keys the stack's package.xml files use that Debian's own rules file (python3-rosdep2's
# debian.yaml) does not define. scripts/install adds this file to the offline rosdep sources, so that
# catkin_lint can check every dependency. Keys follow the names of the upstream rosdistro rules.
eigen:
  debian: [libeigen3-dev]
geographiclib:
  debian: [libgeographiclib-dev]
gtest:
  debian: [libgtest-dev]
gmock:
  debian: [libgmock-dev]
pybind11-dev:
  debian: [pybind11-dev]
python3-geographiclib:
  debian: [python3-geographiclib]
python3-h5py:
  debian: [python3-h5py]
python3-matplotlib:
  debian: [python3-matplotlib]
python3-numpy:
  debian: [python3-numpy]
python3-opencv:
  debian: [python3-opencv]
python3-pil:
  debian: [python3-pil]
python3-psutil:
  debian: [python3-psutil]
python3-pytest:
  debian: [python3-pytest]
python3-scipy:
  debian: [python3-scipy]
python3-tqdm:
  debian: [python3-tqdm]
python3-yaml:
  debian: [python3-yaml]
python3-mujoco-pip:
  debian:
    pip:
      packages: [mujoco]
python3-torch-pip:
  debian:
    pip:
      packages: [torch]
