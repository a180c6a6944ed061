#!/usr/bin/env bash
# Shared set-up for the main command and the test command, idempotent and quick when done:
# Debian packages (libclang for the `fmi` crate's bindgen), the Python virtual environment, and
# what the cross builds and their tests need (rustup targets, mingw-w64, zig, wine, qemu). A cross
# step that cannot complete is reported loudly and skipped: fmu-pack then packs the platforms it
# could build and the tests of the missing ones report themselves skipped with the reason.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

loud() {
  echo "setup: WARNING ********** $* **********" >&2
}

if ! ldconfig -p 2>/dev/null | grep -q 'libclang[-.0-9]*\.so'; then
  echo "setup: installing libclang-dev (needed by the fmi crate's bindgen)"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq libclang-dev >/dev/null
fi

if ! command -v valgrind >/dev/null; then
  echo "setup: installing valgrind (the leak check of the conformance tests)"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq valgrind >/dev/null
fi

venv="$root/.venv"
stamp="$venv/.requirements"
if [ ! -x "$venv/bin/python" ] || ! cmp -s "$root/tests/requirements.txt" "$stamp"; then
  echo "setup: creating the Python environment in .venv"
  python3 -m venv "$venv"
  "$venv/bin/pip" install -q --disable-pip-version-check -r "$root/tests/requirements.txt"
  cp "$root/tests/requirements.txt" "$stamp"
fi

# The study's closed loop: cosim-master as the Python module cosim_master (import/cosim-master-py,
# PyO3), built by maturin (PyPI) into .venv in the workspace's target/ (so it shares the master's
# compiled dependencies), again only when its sources, the master's or Cargo.lock change.
maturin_pin="maturin==1.16.0"
py_stamp="$venv/.cosim-master-py"
py_hash="$maturin_pin $(cd "$root" && find import/cosim-master-py import/cosim-master/src \
  import/cosim-master/csrc import/cosim-master/build.rs import/cosim-master/Cargo.toml Cargo.lock \
  -type f ! -name '*.pyc' | sort | xargs sha256sum | sha256sum | cut -d' ' -f1)"
if [ "$(cat "$py_stamp" 2>/dev/null)" != "$py_hash" ] || ! "$venv/bin/python" -c 'import cosim_master' 2>/dev/null; then
  echo "setup: building the Python module cosim_master (import/cosim-master-py) into .venv"
  "$venv/bin/pip" install -q --disable-pip-version-check "$maturin_pin"
  VIRTUAL_ENV="$venv" "$venv/bin/maturin" develop --release -q \
    -m "$root/import/cosim-master-py/Cargo.toml"
  echo "$py_hash" >"$py_stamp"
fi

# Cross builds. rustup targets for every platform an .fmu carries.
for target in x86_64-pc-windows-gnu aarch64-unknown-linux-gnu x86_64-apple-darwin aarch64-apple-darwin; do
  if ! rustup target list --installed 2>/dev/null | grep -qx "$target"; then
    echo "setup: adding the Rust target $target"
    rustup target add "$target" >/dev/null 2>&1 || loud "rustup target add $target failed: that platform will not be built"
  fi
done

# Debian packages: the win64 linker and Wine to run it; qemu-user and the aarch64 C library and
# compiler for the aarch64-linux tests.
missing=()
command -v x86_64-w64-mingw32-gcc >/dev/null || missing+=(gcc-mingw-w64-x86-64)
command -v wine64 >/dev/null || [ -x /usr/lib/wine/wine64 ] || missing+=(wine64)
command -v qemu-aarch64 >/dev/null || missing+=(qemu-user)
command -v aarch64-linux-gnu-gcc >/dev/null || missing+=(gcc-aarch64-linux-gnu)
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]} (cross builds and their tests)"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  { $sudo_cmd apt-get update -qq &&
    DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}" >/dev/null; } ||
    loud "apt-get install ${missing[*]} failed: the platforms needing them are skipped"
fi

# zig and cargo-zigbuild from PyPI, into .venv: glibc 2.17 Linux binaries and macOS dylibs.
zig_pins="ziglang==0.17.1 cargo-zigbuild==0.24.1"
zig_stamp="$venv/.zig-requirements"
if [ "$(cat "$zig_stamp" 2>/dev/null)" != "$zig_pins" ]; then
  echo "setup: installing $zig_pins into .venv"
  # shellcheck disable=SC2086
  if "$venv/bin/pip" install -q --disable-pip-version-check $zig_pins; then
    echo "$zig_pins" >"$zig_stamp"
  else
    loud "pip install $zig_pins failed: linux64, aarch64-linux, darwin64 and aarch64-darwin will not be built"
  fi
fi
