//! Command-line front end: argument parsing and one module per subcommand.

mod analyse;
mod cross_check;
mod export;
mod forward;
mod inverse;
mod params;
mod plant;
mod simulate;
mod sweep;

use clap::{Parser, Subcommand};

/// Inverse simulation of underwater vehicles, NPS AUV II and REMUS 100 (and their forward models).
#[derive(Parser, Debug)]
#[command(name = "invsim", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Run the forward model on an input history (CSV) and write the response (CSV).
    Forward(forward::ForwardArgs),
    /// Run an inverse simulation case: find the actuator histories that fly a manoeuvre.
    Inverse(inverse::InverseArgs),
    /// Build the FMUs NpsAuv.fmu and Remus100.fmu (Co-Simulation and Model Exchange), NpsAuvInverse.fmu and Remus100Inverse.fmu (Co-Simulation), FMI 2.0 or (--fmi 3) FMI 3.0, with this host's binary and those of the other platforms scripts/cross-build has built.
    Export(export::ExportArgs),
    /// Run any FMI 2.0 or 3.0 FMU, Co-Simulation (fmpy-like) or Model Exchange (a stiff error-controlled solver by default, RK4 for invsim's own FMUs; state, time and step events), optionally in a process of its own (--isolate), and write its outputs.
    Simulate(simulate::SimulateArgs),
    /// Run a system of connected FMUs from an .ssp, .ssd, OspSystemStructure.xml or JSON system file.
    Cosim(simulate::CosimArgs),
    /// Linearise a case's closed loop: eigenvalues, the largest stable step and gains.
    Analyse(analyse::AnalyseArgs),
    /// Recommend output-actuator pairs by the relative gain array.
    Pairing(analyse::PairingArgs),
    /// Sweep a case over settings (full factorial, all cores): a manoeuvre envelope.
    Sweep(sweep::SweepArgs),
    /// List the model's parameters and settings with their defaults and units.
    Params(params::ParamsArgs),
    /// Host one FMU instance for `--isolate` (started by invsim itself: requests on stdin,
    /// replies on stdout).
    #[command(hide = true)]
    FmuHost(FmuHostArgs),
}

/// The arguments invsim gives the process an isolated FMU runs in.
#[derive(clap::Args, Debug)]
struct FmuHostArgs {
    /// The folder the importer unpacked the FMU into.
    fmu: std::path::PathBuf,
    /// How to instantiate it (the importer's words).
    #[arg(long)]
    mode: String,
    /// The instance name.
    #[arg(long)]
    name: String,
    /// Print the FMU's log messages to stderr as they come.
    #[arg(long)]
    echo: bool,
}

/// Every `--set NAME=VALUE` of a command, split and trimmed (one parser for all commands), or
/// an error naming the item without `=`.
pub(crate) fn set_pairs(sets: &[String]) -> Result<Vec<(String, String)>, String> {
    sets.iter()
        .map(|s| invsim::case::set_pair(s).map(|(a, b)| (a.to_string(), b.to_string())))
        .collect()
}

/// Apply every `--set` to a case (each by name, as case files and FMU parameters are).
pub(crate) fn apply_sets(
    case: &mut invsim::case::Case,
    sets: &[String],
) -> Result<(), Box<dyn std::error::Error>> {
    for (n, v) in set_pairs(sets)? {
        case.set(&n, &v)?;
    }
    Ok(())
}

/// Run a parsed command line.
pub fn run(cli: Cli) -> Result<(), Box<dyn std::error::Error>> {
    match cli.command {
        Command::Forward(a) => forward::run(a),
        Command::Params(a) => params::run(a),
        Command::Inverse(a) => inverse::run(a),
        Command::Export(a) => export::run(a),
        Command::Simulate(a) => simulate::run_simulate(a),
        Command::Cosim(a) => simulate::run_cosim(a),
        Command::Analyse(a) => analyse::run_analyse(a),
        Command::Pairing(a) => analyse::run_pairing(a),
        Command::Sweep(a) => sweep::run(a),
        Command::FmuHost(a) => std::process::exit(invsim::import::host::serve(
            &a.fmu, &a.mode, &a.name, a.echo,
        )),
    }
}

#[cfg(test)]
mod tests {
    use clap::CommandFactory;

    /// `--help` explains every command, argument and option: none is listed bare.
    #[test]
    fn every_command_argument_and_option_has_a_help_text() {
        let cli = super::Cli::command();
        let mut bare = Vec::new();
        for sub in cli.get_subcommands() {
            if sub.get_about().is_none() {
                bare.push(sub.get_name().to_string());
            }
            for arg in sub.get_arguments() {
                let id = arg.get_id().as_str();
                if id != "help" && id != "version" && arg.get_help().is_none() {
                    bare.push(format!("{} {id}", sub.get_name()));
                }
            }
        }
        assert!(bare.is_empty(), "no help text: {bare:?}");
        assert!(cli.get_subcommands().count() >= 9);
    }
}
