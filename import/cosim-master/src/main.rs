use cosim_master::{cli, exit, run_args};

fn main() {
    let code = match cli::parse(std::env::args().skip(1)) {
        Ok(cli::Command::Help) => {
            print!("{}", cli::USAGE);
            exit::OK
        }
        Ok(cli::Command::Run(args)) => match run_args(&args) {
            Ok(code) => code,
            Err(e) => {
                eprintln!("error: {e:#}");
                exit::ERROR
            }
        },
        Err(e) => {
            eprintln!("error: {e:#}");
            eprintln!("run 'cosim-master --help' for usage");
            exit::USAGE
        }
    };
    std::process::exit(code);
}
