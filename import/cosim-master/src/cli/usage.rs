//! The text of `--help`: every option, the environment and the exit codes.

pub const USAGE: &str = "\
cosim-master: FMI 2.0 and FMI 3.0 co-simulation master (Gauss-Seidel or Jacobi, fixed
communication step); one system may mix FMUs of both versions

USAGE:
    cosim-master --fmu PATH [--fmu PATH ...] --step H --stop T [--start T0]
                 [--algorithm gauss-seidel|jacobi] [--connections-start initial|zero]
                 [--set INSTANCE.VAR=VALUE ...]
                 --out CSV [--output-interval DT]
                 [--initial-values CSV] [--unpack-limit SIZE] [--quiet]
    cosim-master --ssp FILE [--parameter-set NAME ...] [--step H] [--stop T] [--start T0]
                 [other options as above] --out CSV

OPTIONS:
    --fmu PATH        FMI 2.0 or FMI 3.0 co-simulation FMU (.fmu archive; the version is its
                      modelDescription.xml's fmiVersion). Repeatable; the order is the
                      Gauss-Seidel stepping order. The instance name is the FMU's modelIdentifier.
    --ssp FILE        run the system of an SSP file instead of --fmu: components under their
                      .ssd names (one FMU may appear twice), the .ssd's connections, its
                      parameter bindings as start values (before --set), start and stop time
                      from ssd:DefaultExperiment, the step from the OSP FixedStepAlgorithm
                      annotation (--start, --stop, --step override them); the algorithm
                      defaults to jacobi, as in libcosim. See import/cosim-master/README.md.
    --parameter-set NAME
                      with --ssp: apply only the bound parameter sets of these names
                      (repeatable) [default: every binding of the .ssd]
    --step H          communication step size in s (> 0; see TIME GRID)
    --stop T          stop time in s (> start)
    --start T0        start time in s [default: 0]
    --algorithm A     gauss-seidel (default; also 'gs') or jacobi
    --connections-start C
                      initial (default): in initialization every connected input gets the
                      initial outputs of its source (as libcosim does); zero: no input is set
                      in initialization and every FMU's first fmi2DoStep sees 0 (0.0, false)
                      on each connected input (as fmpy.ssp does)
    --set I.V=VALUE   start value for variable V of instance I, set before
                      fmi2EnterInitializationMode (fmi3EnterInitializationMode); parsed as the
                      declared type (Real, Integer, Boolean: true/false/1/0; FMI 3.0's Float64,
                      Int32, Boolean). Repeatable; several I.V=VALUE may follow one --set.
    --out CSV         result file: time and every output and input of every FMU (I.V columns),
                      one row at T0 after initialization and one per communication step
                      (see RESULT FILES)
    --output-interval DT
                      write a row every DT s instead (a whole multiple of H; the row at T is
                      always written); the loop still exchanges values every step, and the
                      other columns are only read from the FMUs at the rows written
    --initial-values CSV
                      also write every parameter, calculated parameter and --set variable as
                      the FMUs report it after initialization (columns variable, causality,
                      set = the --set value or empty, value)
                      Neither output file may be an --fmu or the other output, under any
                      spelling, symlink or hard link: refused before anything is loaded.
    --unpack-limit SIZE
                      the most that everything extracted from one .fmu (modelDescription.xml,
                      this platform's binary, resources/) may inflate to, counted while
                      inflating whatever the archive declares; bytes, or with K, M or G
                      (KiB, MiB, GiB) [default: 256M]. An archive also extracts at most
                      10000 files. Beyond either it is refused (exit code 1)
    --quiet           do not print the connection list and the run summary
    -h, --help        print this help

CONNECTIONS (--fmu; --ssp takes the .ssd's):
    Every input of an FMU is connected to the output of the same name of another FMU (Real,
    Integer and Boolean, i.e. FMI 3.0's Float64, Int32 and Boolean; types must agree; the
    versions may differ). Unmatched inputs keep their start values. FMI 3.0's independent
    variable (time) is neither connected, nor settable, nor a column.

ALGORITHMS:
    gauss-seidel  for each FMU in --fmu order: set its inputs from the latest outputs of the
                  others, fmi2DoStep(t, h), read its outputs
    jacobi        set all inputs from the outputs at t, then step all FMUs

TIME GRID:
    Communication points are t_k = T0 + k*H (the last one is T); each step passes
    h = t_(k+1) - t_k. T0, H, T and DT must be finite, H and DT > 0, (T - T0)/H at most 1e12,
    and every t_(k+1) must be later than t_k in floating point (so h > 0): --start 1e16
    --step 1 is refused, as 1e16 + 1 rounds to 1e16. Grids of more than 1e6 points are
    checked by a rounding bound that holds whenever H > 9e-16 * (|T0| + |T|); one that the
    bound does not cover is refused.

RESULT FILES:
    --out and --initial-values are comma-separated, lines end with LF. A variable name
    containing a comma, a double quote, CR or LF is written between double quotes, each
    double quote doubled (RFC 4180); other names, and every number, as is. A name starting
    with =, +, - or @ is not prefixed or escaped either: spreadsheets may take such a cell for
    a formula, so import the files as data.

ARCHIVES:
    The same rules for FMI 2.0 and FMI 3.0 archives (library binaries/linux64/ID.so, or
    binaries/x86_64-linux/ID.so for FMI 3.0). A modelIdentifier must be one safe file name (1 to 128 of A-Z a-z 0-9 _ - ., starting with
    a letter, digit or _); resources/ entries must be relative paths without '.', '..' or empty
    components, and not symbolic links. An archive breaking a rule is refused (exit code 1)
    before any file is written. Files are extracted into a fresh directory under TMPDIR
    (default /tmp), deleted at exit.

ENVIRONMENT:
    COSIM_MASTER_CACHE  binary cache directory (a relative one is taken from the current
                      directory); 'off' or empty: no cache. Default: $XDG_CACHE_HOME/cosim-master,
                      or $HOME/.cache/cosim-master when XDG_CACHE_HOME is unset, empty or
                      relative; no cache without an absolute HOME. The directory is created with
                      mode 0700 and used only if it belongs to the user and nobody else can
                      write to it; an entry is used only if its SHA-256 still matches
                      (otherwise it is rewritten, with a warning). A cache that cannot be used
                      gives a warning and the binary is extracted as without one.

EXIT CODES:
    0 success   1 error (files, model description, instantiation, initialization)
    2 usage error (options, the time grid, an output file that is an input)
    3 an FMU returned fmi2Discard from fmi2DoStep (fmi3Discard from fmi3DoStep; result written
    up to the last completed communication point)   4 an FMU returned fmi2Error/fmi2Fatal
    (fmi3Error/fmi3Fatal) while stepping
";
