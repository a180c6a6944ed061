"""Every platform an .fmu carries (fmu-pack --all-platforms): binary sizes, the glibc baseline of
the Linux binaries, the DLLs the Windows binary imports, the Mach-O headers and exports of the
macOS binaries (every fmi2 and fmi3 function), the FMI 3.0 archives' copies of the same libraries,
and closed loops of the Windows binaries under Wine and of the aarch64 Linux binaries under
qemu-user, through the fmi2 and through the fmi3 functions, compared with the native linux64 run. One C driver
(tests/platform-driver/driver.c) runs the loop on every platform. A platform fmu-pack did not build
(target/fmu/platforms.json says why), or a tool that is missing here, makes the tests that need it
report themselves skipped with the reason."""

import json
import math
import os
import re
import shutil
import struct
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from conftest import BUILD_HINT, FMU_DIR, REPO_ROOT, REQUIRED_FMUS, STATE_NAMES
from experiments import EXPERIMENTS

DRIVER_SOURCE = REPO_ROOT / "tests" / "platform-driver" / "driver.c"
PRNG_SOURCE = REPO_ROOT / "tests" / "platform-driver" / "bcryptprimitives.c"
FOLDERS = ("linux64", "win64", "darwin64", "aarch64-darwin", "aarch64-linux")
EXTENSION = {"linux64": "so", "aarch64-linux": "so", "win64": "dll", "darwin64": "dylib", "aarch64-darwin": "dylib"}
MAX_BINARY_BYTES = 1_000_000
MACHO_CPU = {"darwin64": 0x01000007, "aarch64-darwin": 0x0100000C}  # CPU_TYPE_X86_64, CPU_TYPE_ARM64
FMI2_FUNCTIONS = """fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate fmi2Reset
fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal fmi2SetInteger fmi2SetBoolean
fmi2SetString fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate fmi2SerializedFMUstateSize
fmi2SerializeFMUstate fmi2DeSerializeFMUstate fmi2GetDirectionalDerivative
fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives fmi2DoStep fmi2CancelStep fmi2GetStatus
fmi2GetRealStatus fmi2GetIntegerStatus fmi2GetBooleanStatus fmi2GetStringStatus
fmi2EnterEventMode fmi2NewDiscreteStates fmi2EnterContinuousTimeMode fmi2CompletedIntegratorStep
fmi2SetTime fmi2SetContinuousStates fmi2GetDerivatives fmi2GetEventIndicators fmi2GetContinuousStates
fmi2GetNominalsOfContinuousStates""".split()
# Every function of fmi3Functions.h (fmpy ships the header): the same library exports both APIs.
FMI3_FUNCTIONS = sorted(set(re.findall(
    r"^#define (fmi3\w+)\s+fmi3FullName",
    (Path(__import__("fmpy").__file__).parent / "c-code" / "fmi3Functions.h").read_text(), flags=re.M)))
FMI_FUNCTIONS = set(FMI2_FUNCTIONS) | set(FMI3_FUNCTIONS)
# What a binary may export besides the fmi2 and fmi3 functions (the runtime's description symbols).
EXTRA_EXPORTS = {"unicycle_fmu_model_description", "unicycle_fmu_documentation"}
FMI3_FOLDER = {"linux64": "x86_64-linux", "win64": "x86_64-windows", "darwin64": "x86_64-darwin",
               "aarch64-darwin": "aarch64-darwin", "aarch64-linux": "aarch64-linux"}
# DLLs every Windows installation has (Rust's std needs these; bcryptprimitives since Windows 10).
WINDOWS_SYSTEM_DLLS = {"kernel32.dll", "ntdll.dll", "advapi32.dll", "bcryptprimitives.dll", "ws2_32.dll",
                       "userenv.dll", "msvcrt.dll", "bcrypt.dll", "shell32.dll", "ole32.dll"}
LOOP_SECONDS, H = 1.0, 1e-3
# Experiment 5-1 (FeedbackLinearization, torque strategy) and the voltage-strategy loop of 5-2
# (AdaptiveFuzzy), each for 1 s.
_E51, _E52 = EXPERIMENTS["5-1"], EXPERIMENTS["5-2"]
LOOPS = {
    "FeedbackLinearization": ({"beta": _E51.lean, "xi": _E51.lean}, {}, ("T_theta", "T_psi")),
    "AdaptiveFuzzy": ({"beta": _E52.lean, "xi": _E52.lean, "actuation": _E52.plant["actuation"], "equations": 1,
                       "d_amplitude": float(_E52.plant["d_amplitude"]), "d_omega": _E52.plant["d_omega"]},
                      {"equations": 1}, _E52.commands),
}


@pytest.fixture(scope="module")
def manifest() -> dict:
    path = FMU_DIR / "platforms.json"
    if not path.is_file():
        pytest.fail(f"{path} is missing: {BUILD_HINT}", pytrace=False)
    return json.loads(path.read_text())


def need_platform(manifest: dict, folder: str) -> None:
    entry = manifest.get(folder)
    if entry is None:
        pytest.skip(f"{folder} not packed: target/fmu was built by `fmu-pack` without --all-platforms")
    if not entry["built"]:
        pytest.skip(f"{folder} not built by fmu-pack: {entry['reason']}")


def need_tool(name: str, *alternatives: str) -> str:
    for candidate in (name, *alternatives):
        found = shutil.which(candidate)
        if found:
            return found
    pytest.skip(f"{name} not found here (scripts/setup.sh installs it)")


def binary_bytes(model_id: str, folder: str, version: int = 2) -> bytes:
    """The library of `folder`'s platform in the FMI 2.0 archive (`version=3`: in the FMI 3.0
    archive, under the platform's <arch>-<os> folder)."""
    if version == 3:
        with zipfile.ZipFile(FMU_DIR / "fmi3" / f"{model_id}.fmu") as z:
            return z.read(f"binaries/{FMI3_FOLDER[folder]}/{model_id}.{EXTENSION[folder]}")
    with zipfile.ZipFile(FMU_DIR / f"{model_id}.fmu") as z:
        return z.read(f"binaries/{folder}/{model_id}.{EXTENSION[folder]}")


def extract(model_id: str, folder: str, directory: Path, name: str, version: int = 2) -> Path:
    path = directory / name
    path.write_bytes(binary_bytes(model_id, folder, version))
    return path


@pytest.mark.parametrize("folder", FOLDERS)
@pytest.mark.parametrize("model_id", REQUIRED_FMUS)
def test_every_fmu_carries_a_binary_of_at_most_1_mb(manifest, model_id, folder):
    """At most 1 MB per architecture: the universal darwin64 file holds two."""
    need_platform(manifest, folder)
    data = binary_bytes(model_id, folder)
    sizes = [len(s) for s in macho_slices(data).values()] if "darwin" in folder else [len(data)]
    print(f"{model_id} binaries/{folder}: {len(data)} bytes, per architecture {sizes}")
    assert len(data) > 0
    assert max(sizes) <= MAX_BINARY_BYTES


def test_no_debug_information_in_the_fmus():
    for model_id in REQUIRED_FMUS:
        with zipfile.ZipFile(FMU_DIR / f"{model_id}.fmu") as z:
            names = z.namelist()
        assert not [n for n in names if n.endswith((".pdb", ".dSYM", ".debug", ".dwp"))], names


def elf_section_names(data: bytes) -> list[str]:
    """Section names of a little-endian 64-bit ELF file."""
    assert data[:4] == b"\x7fELF" and data[4] == 2 and data[5] == 1, "not a 64-bit little-endian ELF"
    shoff, = struct.unpack_from("<Q", data, 0x28)
    shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 0x3A)
    def header(i):
        return struct.unpack_from("<IIQQQQ", data, shoff + i * shentsize)
    strtab_offset = header(shstrndx)[4]
    names = []
    for i in range(shnum):
        start = strtab_offset + header(i)[0]
        names.append(data[start:data.index(b"\0", start)].decode())
    return names


@pytest.mark.parametrize("folder", ("linux64", "aarch64-linux"))
@pytest.mark.parametrize("model_id", REQUIRED_FMUS)
def test_linux_binaries_need_glibc_2_17_at_most_and_carry_no_debug_sections(manifest, model_id, folder, tmp_path):
    need_platform(manifest, folder)
    if not manifest[folder]["target"].endswith(".2.17"):
        pytest.skip(f"{folder} is the host build ({manifest[folder]['target']}), not the glibc 2.17 one: "
                    f"{manifest[folder].get('fallback') or 'fmu-pack ran without --all-platforms'}")
    readelf = need_tool("readelf")
    path = extract(model_id, folder, tmp_path, "lib.so")
    data = path.read_bytes()
    machine, = struct.unpack_from("<H", data, 0x12)
    assert machine == {"linux64": 62, "aarch64-linux": 183}[folder]  # EM_X86_64, EM_AARCH64
    assert not [s for s in elf_section_names(data) if s.startswith(".debug")]
    out = subprocess.run([readelf, "--version-info", "-W", str(path)], capture_output=True, text=True, check=True).stdout
    versions = {tuple(int(x) for x in m.groups() if x) for m in re.finditer(r"Name: GLIBC_(\d+)\.(\d+)(?:\.(\d+))?", out)}
    assert versions, out
    print(f"{model_id} {folder}: highest GLIBC_ version required {'.'.join(map(str, max(versions)))}")
    assert max(versions) <= (2, 17)


def pe_layout(data: bytes):
    """(start of the PE32+ optional header, a function mapping an RVA to a file offset)."""
    pe, = struct.unpack_from("<I", data, 0x3C)
    assert data[pe:pe + 4] == b"PE\0\0"
    machine, nsections, _, _, _, optsize, _ = struct.unpack_from("<HHIIIHH", data, pe + 4)
    assert machine == 0x8664, hex(machine)  # x86-64
    opt = pe + 24
    assert struct.unpack_from("<H", data, opt)[0] == 0x20B  # PE32+
    sections = [struct.unpack_from("<8sIIII", data, opt + optsize + 40 * i) for i in range(nsections)]

    def offset(rva):
        for _, vsize, vaddr, rawsize, rawptr in sections:
            if vaddr <= rva < vaddr + max(vsize, rawsize):
                return rva - vaddr + rawptr
        raise ValueError(hex(rva))

    return opt, offset


def c_string(data: bytes, start: int) -> str:
    return data[start:data.index(b"\0", start)].decode()


def pe_imported_dlls(data: bytes) -> set[str]:
    """The DLL names in a PE32+ file's import directory (data directory 1)."""
    opt, offset = pe_layout(data)
    dlls, at = set(), offset(struct.unpack_from("<I", data, opt + 112 + 8)[0])
    while (name_rva := struct.unpack_from("<IIIII", data, at)[3]) != 0:
        dlls.add(c_string(data, offset(name_rva)).lower())
        at += 20
    return dlls


def pe_exports(data: bytes) -> set[str]:
    """The names in a PE32+ file's export directory (data directory 0)."""
    opt, offset = pe_layout(data)
    d = offset(struct.unpack_from("<I", data, opt + 112)[0])
    nnames, = struct.unpack_from("<I", data, d + 24)
    names = offset(struct.unpack_from("<I", data, d + 32)[0])
    return {c_string(data, offset(struct.unpack_from("<I", data, names + 4 * i)[0])) for i in range(nnames)}


@pytest.mark.parametrize("model_id", REQUIRED_FMUS)
def test_win64_dll_imports_only_system_dlls_and_exports_every_fmi2_and_fmi3_function(manifest, model_id):
    need_platform(manifest, "win64")
    data = binary_bytes(model_id, "win64")
    dlls = pe_imported_dlls(data)
    print(f"{model_id} win64 imports {sorted(dlls)}")
    assert dlls and dlls <= WINDOWS_SYSTEM_DLLS | {d for d in dlls if d.startswith("api-ms-win-")}, dlls
    exports = pe_exports(data)
    assert len(FMI3_FUNCTIONS) > 70
    missing = FMI_FUNCTIONS - exports
    assert not missing, missing
    assert exports <= FMI_FUNCTIONS | EXTRA_EXPORTS, sorted(exports - FMI_FUNCTIONS)[:10]


def uleb128(data: bytes, at: int) -> tuple[int, int]:
    value, shift = 0, 0
    while True:
        b = data[at]
        at += 1
        value |= (b & 0x7F) << shift
        shift += 7
        if b < 0x80:
            return value, at


def export_trie_names(data: bytes, start: int) -> set[str]:
    """The names in a Mach-O export trie (what dyld resolves symbols from)."""
    names, todo = set(), [(0, "")]
    while todo:
        node, prefix = todo.pop()
        at = start + node
        terminal_size, at = uleb128(data, at)
        if terminal_size:
            names.add(prefix)
        at += terminal_size
        children, at = data[at], at + 1
        for _ in range(children):
            end = data.index(b"\0", at)
            edge = data[at:end].decode()
            child, at = uleb128(data, end + 1)
            todo.append((child, prefix + edge))
    return names


def macho_dylib_exports(data: bytes, cpu: int) -> set[str]:
    """Checks a thin 64-bit Mach-O dylib of CPU type `cpu` and returns the names its export trie
    exports (LC_DYLD_INFO[_ONLY] or LC_DYLD_EXPORTS_TRIE), without the leading underscore."""
    magic, cputype, _, filetype, ncmds, _, _, _ = struct.unpack_from("<IiiIIIII", data, 0)
    assert magic == 0xFEEDFACF, hex(magic)
    assert cputype == cpu, hex(cputype)
    assert filetype == 6, filetype  # MH_DYLIB
    at, tries = 32, []
    for _ in range(ncmds):
        cmd, size = struct.unpack_from("<II", data, at)
        if cmd in (0x22, 0x80000022):  # LC_DYLD_INFO, LC_DYLD_INFO_ONLY
            tries.append(struct.unpack_from("<II", data, at + 40))
        elif cmd == 0x80000033:  # LC_DYLD_EXPORTS_TRIE
            tries.append(struct.unpack_from("<II", data, at + 8))
        at += size
    assert tries, "no export trie"
    names = set().union(*(export_trie_names(data, off) for off, size in tries if size))
    return {n[1:] for n in names if n.startswith("_")}


def macho_slices(data: bytes) -> dict[int, bytes]:
    """CPU type -> thin Mach-O file: the slices of a universal file (`<mach-o/fat.h>`, big-endian
    header), or the file itself when it is thin."""
    magic, = struct.unpack_from(">I", data, 0)
    if magic != 0xCAFEBABE:
        return {struct.unpack_from("<i", data, 4)[0]: data}
    n, = struct.unpack_from(">I", data, 4)
    slices = {}
    for i in range(n):
        cputype, _, offset, size, align = struct.unpack_from(">iiIII", data, 8 + 20 * i)
        assert offset % (1 << align) == 0, (hex(cputype), offset, align)
        slices[cputype] = data[offset:offset + size]
    return slices


@pytest.mark.parametrize("folder", ("darwin64", "aarch64-darwin"))
@pytest.mark.parametrize("model_id", REQUIRED_FMUS)
def test_macos_binary_is_a_dylib_of_its_architectures_exporting_every_fmi2_and_fmi3_function(manifest, model_id, folder):
    """macOS binaries are built but cannot run here: their headers and exports are checked.
    binaries/darwin64 is universal (x86_64 and arm64, the only macOS folder FMI 2.0 importers
    read); its arm64 slice is the aarch64-darwin library byte for byte."""
    need_platform(manifest, folder)
    slices = macho_slices(binary_bytes(model_id, folder))
    if folder == "darwin64":
        need_platform(manifest, "aarch64-darwin")
        assert set(slices) == set(MACHO_CPU.values()), [hex(c) for c in slices]
        assert slices[MACHO_CPU["aarch64-darwin"]] == binary_bytes(model_id, "aarch64-darwin")
    else:
        assert set(slices) == {MACHO_CPU[folder]}
    for cpu, data in slices.items():
        exports = macho_dylib_exports(data, cpu)
        fmi2 = sorted(e for e in exports if e.startswith("fmi2"))
        print(f"{model_id} {folder} {cpu:#x}: {len(exports)} exports, {len(fmi2)} of them fmi2 functions")
        missing = FMI_FUNCTIONS - exports
        assert not missing, missing
        # Only the FMU's interface: a linker that ignores rustc's export list exports every Rust symbol.
        assert exports <= FMI_FUNCTIONS | EXTRA_EXPORTS, sorted(exports - FMI_FUNCTIONS)[:10]


@pytest.mark.parametrize("folder", FOLDERS)
@pytest.mark.parametrize("model_id", REQUIRED_FMUS)
def test_the_fmi3_archive_carries_the_same_library_under_its_platform_tuple(manifest, model_id, folder):
    """FMI 3.0 names a folder per architecture: the macOS libraries go in thin (darwin64's x86_64
    slice is the x86_64-darwin library)."""
    need_platform(manifest, folder)
    with zipfile.ZipFile(FMU_DIR / "fmi3" / f"{model_id}.fmu") as z:
        fmi3 = z.read(f"binaries/{FMI3_FOLDER[folder]}/{model_id}.{EXTENSION[folder]}")
    fmi2 = binary_bytes(model_id, folder)
    if folder == "darwin64":
        fmi2 = macho_slices(fmi2)[MACHO_CPU["darwin64"]]
    assert fmi3 == fmi2


def test_the_aarch64_linux_fmi2_variant_validates_and_carries_the_aarch64_binary(manifest):
    need_platform(manifest, "aarch64-linux")
    for model_id in REQUIRED_FMUS:
        path = FMU_DIR / "aarch64-linux-fmi2" / f"{model_id}.fmu"
        assert validate_fmu(str(path)) == [], path
        with zipfile.ZipFile(path) as z:
            linux64 = z.read(f"binaries/linux64/{model_id}.so")
        assert linux64 == binary_bytes(model_id, "aarch64-linux")
        assert struct.unpack_from("<H", linux64, 0x12)[0] == 183  # EM_AARCH64


# --------------------------------------------------------------------------------------------
# Closed loops through the C driver


def driver_items(controller: str) -> list[str]:
    """Start values and connections of the loop, by value reference from the model descriptions."""
    plant_sets, ctrl_sets, outputs = LOOPS[controller]
    md = {m: read_model_description(str(FMU_DIR / f"{m}.fmu")) for m in ("UnicyclePlant", controller)}
    var = {m: {v.name: v for v in d.modelVariables} for m, d in md.items()}
    items = []
    for who, model, sets in (("p", "UnicyclePlant", plant_sets), ("c", controller, ctrl_sets)):
        for name, value in sets.items():
            v = var[model][name]
            kind = {"Real": "r", "Integer": "i"}[v.type]
            items.append(f"{who}:{kind}:{v.valueReference}={value!r}")
    items += [f"x:{var['UnicyclePlant'][n].valueReference}={var[controller][n].valueReference}" for n in STATE_NAMES]
    items += [f"u:{var[controller][n].valueReference}={var['UnicyclePlant'][n].valueReference}" for n in outputs]
    return items


def guid(model_id: str) -> str:
    return read_model_description(str(FMU_DIR / f"{model_id}.fmu")).guid


def driver_args(controller: str, plant_lib: str, ctrl_lib: str, version: int = 2) -> list[str]:
    """The driver's command line; `version=3` runs the loop through the fmi3 functions (the
    instantiationToken is the FMI 2.0 GUID, the value references are the same)."""
    return [*(["--fmi3"] if version == 3 else []), plant_lib, guid("UnicyclePlant"), ctrl_lib,
            guid(controller), str(round(LOOP_SECONDS / H)), repr(H), *driver_items(controller)]


def parse(stdout: str) -> np.ndarray:
    rows = np.array([[float(x) for x in line.split(",")] for line in stdout.splitlines()])
    assert rows.shape == (round(LOOP_SECONDS / H), 1 + len(STATE_NAMES)), rows.shape
    assert np.all(np.isfinite(rows))
    return rows


def compile_driver(compiler: str, output: Path, *extra: str) -> Path:
    subprocess.run([compiler, "-O1", "-o", str(output), str(DRIVER_SOURCE), *extra], check=True)
    return output


@pytest.fixture(scope="module")
def native_loops(manifest, tmp_path_factory) -> dict[str, np.ndarray]:
    need_platform(manifest, "linux64")
    d = tmp_path_factory.mktemp("native")
    driver = compile_driver(need_tool("gcc", "cc"), d / "driver", "-ldl")
    out = {}
    for controller in LOOPS:
        plant = extract("UnicyclePlant", "linux64", d, "plant.so")
        ctrl = extract(controller, "linux64", d, f"{controller}.so")
        res = subprocess.run([str(driver), *driver_args(controller, str(plant), str(ctrl))],
                             capture_output=True, text=True, timeout=120)
        assert res.returncode == 0, res.stderr
        out[controller] = parse(res.stdout)
    return out


def test_native_driver_loop_matches_the_paper_experiment(native_loops):
    """The driver's loop is experiment 5-1: after 1 s the lean has decayed from its start."""
    rows = native_loops["FeedbackLinearization"]
    beta = rows[:, 1 + STATE_NAMES.index("beta")]
    print(f"native 5-1: beta(1 s) = {math.degrees(beta[-1]):.4f} deg")
    assert abs(beta[-1]) < _E51.lean * 0.5


def compare(native: np.ndarray, other: np.ndarray, label: str) -> None:
    assert np.array_equal(native[:, 0], other[:, 0])
    angles = [1 + STATE_NAMES.index(n) for n in ("theta", "psi", "beta", "xi")]
    d = np.max(np.abs(native[:, angles] - other[:, angles]))
    print(f"{label}: max angle difference to linux64 {d:.3g} rad over {len(native)} steps")
    assert d <= 1e-9


@pytest.mark.parametrize("version", [2, 3])
@pytest.mark.parametrize("controller", LOOPS)
def test_aarch64_linux_binaries_under_qemu_equal_native(manifest, native_loops, controller, version, tmp_path):
    need_platform(manifest, "aarch64-linux")
    qemu = need_tool("qemu-aarch64", "qemu-aarch64-static")
    sysroot = Path("/usr/aarch64-linux-gnu")
    if not (sysroot / "lib").is_dir():
        pytest.skip(f"{sysroot} missing (Debian: gcc-aarch64-linux-gnu brings the aarch64 C library)")
    driver = compile_driver(need_tool("aarch64-linux-gnu-gcc"), tmp_path / "driver", "-ldl")
    plant = extract("UnicyclePlant", "aarch64-linux", tmp_path, "plant.so", version)
    ctrl = extract(controller, "aarch64-linux", tmp_path, f"{controller}.so", version)
    args = driver_args(controller, str(plant), str(ctrl), version)
    res = subprocess.run([qemu, "-L", str(sysroot), str(driver), *args], capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stderr
    compare(native_loops[controller], parse(res.stdout), f"aarch64-linux under qemu, FMI {version}, {controller}")


@pytest.fixture(scope="module")
def wine(manifest, tmp_path_factory) -> tuple[list[str], Path, dict]:
    """A fresh Wine prefix and a folder with the Windows driver and the ProcessPrng stand-in."""
    need_platform(manifest, "win64")
    wine = need_tool("wine64", "wine", "/usr/lib/wine/wine64")
    cc = need_tool("x86_64-w64-mingw32-gcc")
    d = tmp_path_factory.mktemp("win64")
    compile_driver(cc, d / "driver.exe")
    subprocess.run([cc, "-O1", "-shared", "-o", str(d / "bcryptprimitives.dll"), str(PRNG_SOURCE), "-ladvapi32"],
                   check=True)
    env = dict(os.environ, WINEPREFIX=str(d / "prefix"), WINEDEBUG="-all",
               WINEDLLOVERRIDES="mscoree,mshtml=;bcryptprimitives=n")
    return [wine], d, env


@pytest.mark.parametrize("version", [2, 3])
@pytest.mark.parametrize("controller", LOOPS)
def test_win64_binaries_under_wine_equal_native(wine, native_loops, controller, version):
    command, d, env = wine
    plant, ctrl = f"plant{version}.dll", f"{controller}{version}.dll"
    for model_id, name in (("UnicyclePlant", plant), (controller, ctrl)):
        extract(model_id, "win64", d, name, version)
    res = subprocess.run([*command, "driver.exe", *driver_args(controller, plant, ctrl, version)],
                         cwd=d, env=env, capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stderr[-3000:]
    compare(native_loops[controller], parse(res.stdout.replace("\r", "")), f"win64 under Wine, FMI {version}, {controller}")
