#pragma once
/** The command-line flag of each engine option, and the one mapping of engine option errors
 *  (which name what an option means: "flight number", "mesh columns") to the flags that set
 *  them ("--flight", "--columns"). */
#include "batch/batch_option.hpp"
#include "core/errors.hpp"
#include "sim/sim_option.hpp"
#include "ski/solve_option.hpp"
#include "xc/score_option.hpp"

namespace optiline::cli {

/** The flag that sets a ski solve option. */
const char* flag(ski::SolveOption option);

/** The flag that sets an XC scoring option. */
const char* flag(xc::ScoreOption option);

/** The flag that sets a simulated-flight setting. */
const char* flag(sim::SimOption option);

/** The flag that sets a batch setting. */
const char* flag(batch::BatchOption option);

/** Runs `f` (a call into an engine), rethrowing an engine OptionError as a core::InputError at
 *  the option's flag; every other error passes through. */
template <typename F>
auto at_flags(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const ski::OptionError& e) {
    throw core::InputError(flag(e.option()), e.message());
  } catch (const xc::OptionError& e) {
    throw core::InputError(flag(e.option()), e.message());
  } catch (const sim::OptionError& e) {
    throw core::InputError(flag(e.option()), e.message());
  } catch (const batch::OptionError& e) {
    throw core::InputError(flag(e.option()), e.message());
  }
}

}  // namespace optiline::cli
