#include "fracas/driver/RunLoop.hpp"

#include "fracas/driver/EnergyLog.hpp"
#include "fracas/driver/StopRequest.hpp"
#include "fracas/faults/CausalityGuard.hpp"
#include "fracas/Backend.hpp"
#include "fracas/Errors.hpp"
#include "fracas/RecordSchedule.hpp"
#include "fracas/Version.hpp"
#include "fracas/output/Checkpoint.hpp"
#include "fracas/output/ResultsWriter.hpp"
#include "fracas/output/RunDirectory.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace fracas::driver {

namespace {

using Clock = std::chrono::steady_clock;

long stepsPer(double interval, double dt, long fallback) {
  return interval > 0.0 ? std::max(1L, std::lround(interval / dt)) : fallback;
}

std::string formatSeconds(double s) {
  std::ostringstream out;
  if (s < 120) out << std::fixed << std::setprecision(1) << s << " s";
  else if (s < 7200) out << std::fixed << std::setprecision(1) << s / 60 << " min";
  else out << std::fixed << std::setprecision(1) << s / 3600 << " h";
  return out.str();
}

// JSON has no inf or NaN: a non-finite value is written as null.
std::string jsonNumber(double value) {
  if (!std::isfinite(value)) return "null";
  std::ostringstream out;
  out << std::setprecision(10) << value;
  return out.str();
}

// The largest energy error and max speed seen at the balance checks of the run, kept across restarts.
struct RunPeaks {
  double balanceError = 0.0;
  double maxSpeed = 0.0;
  void update(double balance, double speed) {
    balanceError = std::max(balanceError, std::abs(balance));
    maxSpeed = std::max(maxSpeed, speed);
  }
};

// Wall seconds spent writing output (snapshots, module series, energy rows, checkpoints) inside the time loop.
struct OutputClock {
  double seconds = 0.0;
  template <class F>
  void time(F&& write) {
    const auto start = Clock::now();
    write();
    seconds += std::chrono::duration<double>(Clock::now() - start).count();
  }
};

// The set-up's phases: the process's start (MPI, Kokkos; measured by the caller), then the scene's own.
std::vector<std::pair<std::string, double>> setupPhases(const Scene& scene, const RunOptions& options) {
  std::vector<std::pair<std::string, double>> phases{{"start", options.startSeconds}};
  for (const auto& phase : scene.setupSeconds()) phases.push_back(phase);
  return phases;
}

void writeSummary(const std::string& path, const Scene& scene, double wallSeconds, long stepsRun,
                  double balanceError, double maxSpeed, const RunPeaks& peaks, double outputSeconds,
                  const std::vector<std::pair<std::string, double>>& setup) {
  const auto& mesh = scene.mesh();
  const double dt = scene.integrator().timeStep();
  const double updatesPerSecond = wallSeconds > 0 ? mesh.numGlobalElements() * stepsRun / wallSeconds : 0.0;
  std::ofstream out(path);
  out << "{\n"
      << "  \"fracas_version\": \"" << FRACAS_VERSION << "\",\n"
      << "  \"scene\": \"" << scene.settings().name << "\",\n"
      << "  \"ranks\": " << mesh.comm()->getSize() << ",\n"
      << "  \"kokkos_backend\": \"" << backend().space << "\",\n"
      << "  \"threads_per_rank\": " << backend().threads << ",\n"
      << "  \"nodes\": " << mesh.numGlobalNodes() << ",\n"
      << "  \"elements\": " << mesh.numGlobalElements() << ",\n"
      << "  \"time_step_s\": " << jsonNumber(dt) << ",\n"
      << "  \"stable_time_step_s\": " << jsonNumber(scene.stableLimit().dt) << ",\n"
      << "  \"substeps\": " << scene.integrator().substeps() << ",\n"
      << "  \"steps\": " << scene.integrator().stepCount() << ",\n"
      << "  \"steps_this_run\": " << stepsRun << ",\n"
      << "  \"simulated_time_s\": " << jsonNumber(scene.integrator().time()) << ",\n"
      << "  \"wall_time_s\": " << jsonNumber(wallSeconds) << ",\n"
      << "  \"output_time_s\": " << jsonNumber(outputSeconds) << ",\n"
      << "  \"setup_time_s\": {";
  for (size_t k = 0; k < setup.size(); ++k)
    out << (k ? ", " : "") << "\"" << setup[k].first << "\": " << jsonNumber(setup[k].second);
  out << "},\n";
  // Modules' numbers, grouped: "faults": {"fault": {"R0_m": ...}}.
  std::map<std::string, std::vector<Module::SummaryNumbers>> groups;
  for (const auto& m : scene.integrator().modules()) {
    auto numbers = m->summaryNumbers();
    if (!numbers.group.empty()) groups[numbers.group].push_back(std::move(numbers));
  }
  for (const auto& [group, members] : groups) {
    out << "  \"" << group << "\": {";
    for (size_t k = 0; k < members.size(); ++k) {
      out << (k ? ", " : "") << "\"" << members[k].name << "\": {";
      for (size_t j = 0; j < members[k].values.size(); ++j)
        out << (j ? ", " : "") << "\"" << members[k].values[j].first << "\": " << jsonNumber(members[k].values[j].second);
      out << "}";
    }
    out << "},\n";
  }
  out << "  \"element_updates_per_s\": " << jsonNumber(updatesPerSecond) << ",\n"
      << "  \"max_speed_m_per_s\": " << jsonNumber(maxSpeed) << ",\n"
      << "  \"peak_max_speed_m_per_s\": " << jsonNumber(peaks.maxSpeed) << ",\n"
      << "  \"energy_balance_relative_error\": " << jsonNumber(balanceError) << ",\n"
      << "  \"peak_energy_balance_relative_error\": " << jsonNumber(peaks.balanceError) << ",\n"
      << "  \"energy_balance_tolerance\": " << jsonNumber(scene.settings().run.balanceTolerance) << "\n"
      << "}\n";
}

// The scene's faults, watched for fronts that outrun the P wave.
faults::CausalityGuard causalityGuard(Scene& scene) {
  std::vector<const faults::FaultModule*> faultModules;
  bool pulse = false;
  for (const auto& m : scene.integrator().modules()) {
    if (const auto* f = dynamic_cast<const faults::FaultModule*>(m.get())) faultModules.push_back(f);
    pulse = pulse || m->disturbsEverywhere();
  }
  return faults::CausalityGuard(faultModules, scene.material().pWaveSpeed(), scene.integrator().timeStep(), pulse);
}

}  // namespace

RunOutcome runScene(Scene& scene, const RunOptions& options) {
  const auto& settings = scene.settings();
  const auto& mesh = scene.mesh();
  auto& integrator = scene.integrator();
  auto& registry = scene.registry();
  const auto& comm = *mesh.comm();
  const bool root = comm.getRank() == 0;
  const bool quiet = options.quiet || settings.run.quiet;

  // The energy balance is measured from the state the run started in, which a restart must restore too.
  double initialTotal = 0.0;
  registry.add({"initial energy", Location::Global, {"value"}, "J/m", false, true,
                [&](std::vector<double>& v) { v = {initialTotal}; },
                [&](const std::vector<double>& v) { initialTotal = v.at(0); }});
  RunPeaks peaks;
  registry.add({"run peaks", Location::Global, {"balance error", "max speed"}, "-", false, true,
                [&](std::vector<double>& v) { v = {peaks.balanceError, peaks.maxSpeed}; },
                [&](const std::vector<double>& v) { peaks = {v.at(0), v.at(1)}; }});

  RunDirectory directory(settings.output.directory,
                         options.restart ? RunDirectory::Mode::Resume : RunDirectory::Mode::Fresh, comm);
  try {
    long resumeStep = -1;
    if (options.restart) {
      const CheckpointInfo info = readLatestCheckpoint(directory.checkpointPath(), mesh, registry, scene.record());
      integrator.restored();
      resumeStep = info.step;
      for (const auto& skipped : info.skipped)
        std::cerr << "fracas: warning: skipped the damaged checkpoint " << skipped << "\n";
      if (!info.skipped.empty()) std::cerr << "fracas: warning: restarting from the older " << info.file << "\n";
      if (root && !quiet)
        std::cout << "restarting from " << info.file << " (step " << info.step << ", t = " << info.time << " s)\n";
    } else {
      integrator.initialize();
      initialTotal = integrator.energy().total();
    }
    ResultsWriter writer(mesh, registry, directory.workPath(), settings.output.fields, resumeStep);
    EnergyLog energyLog(directory.workPath() + "/energy.csv", root, resumeStep);
    for (const auto& m : integrator.modules()) m->openOutput(directory.workPath(), resumeStep);
    if (!options.restart) {
      for (const auto& m : integrator.modules()) m->writeOutput(integrator.currentState(), 0, false);
      writer.writeSnapshot(0, 0.0);
      energyLog.append(0, 0.0, integrator.energy(), initialTotal);
      peaks.update(0.0, integrator.maxSpeed());
    }

    const double dt = integrator.timeStep();
    const long total = scene.numSteps();
    const RecordSchedule snapshots(settings.output.interval, dt, total);
    const RecordSchedule energyRows(settings.output.energyInterval, dt, total);
    EnergyLedger energyBefore;  // the step before a row's time, when energyKept
    bool energyKept = false;
    const long checkpointEvery = stepsPer(settings.checkpoint.interval, dt, 0);
    // The checks count short steps (multi-rate stepping takes `substeps` per step), so that they come as soon
    // after a blow-up as in a single-rate run.
    const long substeps = integrator.substeps();
    const long finiteCheckEvery = std::max(1L, 100 / substeps);
    constexpr long signalCheckEvery = 20;
    // The balance is judged from this step on: a nucleation's sudden stress drop makes the first few steps'
    // relative error large (0.2 at step 3 of the quick planar scene, 0.015 at step 30) while energies are small.
    const long balanceWarmUpSteps = (50 + substeps - 1) / substeps;
    // Judged at least this often, whatever the energy rows' interval: a blow-up's peak may fall between rows.
    const long balanceCheckEvery = std::max(1L, 100 / substeps);

    if (options.restart) {
      // The kept state of a record time inside the next step was lost with the interruption: it is this one.
      if (snapshots.keepForNext(resumeStep, integrator.time())) writer.keepForBlend();
      if (energyRows.keepForNext(resumeStep, integrator.time())) energyBefore = integrator.energy(), energyKept = true;
      for (const auto& m : integrator.modules()) m->resumeOutput(integrator.currentState(), resumeStep);
    }
    faults::CausalityGuard causality = causalityGuard(scene);

    installStopHandlers();  // the app installs them earlier; a host application may not have
    const auto start = Clock::now();
    auto lastProgress = start;
    const long firstStep = integrator.stepCount();
    OutputClock output;
    while (integrator.stepCount() < total) {
      integrator.step();
      const long s = integrator.stepCount();
      const bool last = s == total;
      const RecordSchedule::Due snapshot = snapshots.due(s, integrator.time(), last);
      if ((s % finiteCheckEvery == 0 || snapshot.record) && !integrator.allFinite()) {
        std::ostringstream msg;
        msg << "the solution became non-finite at step " << s << " (t = " << integrator.time() << " s): the "
            << scene.describeTimeStep() << " is unstable or the scene is ill-posed";
        throw RunError(msg.str());
      }
      output.time([&] {
        if (snapshot.record) writer.writeSnapshot(s, snapshot.time, snapshot.weight);
        if (snapshots.keepForNext(s, integrator.time())) writer.keepForBlend();
        for (const auto& m : integrator.modules()) m->writeOutput(integrator.currentState(), s, last);
      });
      causality.check(comm);
      const RecordSchedule::Due energyRow = energyRows.due(s, integrator.time(), last);
      const bool keepEnergy = energyRows.keepForNext(s, integrator.time());
      if (energyRow.record || keepEnergy || s % balanceCheckEvery == 0) {
        const EnergyLedger energy = integrator.energy();
        if (energyRow.record)
          output.time([&] {
            const bool between = energyRow.weight < 1.0 && energyKept;
            energyLog.append(s, energyRow.time,
                             between ? EnergyLog::blend(energyBefore, energy, energyRow.weight) : energy,
                             initialTotal);
          });
        energyKept = keepEnergy;
        if (keepEnergy) energyBefore = energy;
        const double error = EnergyLog::relativeEnergyError(energy, initialTotal);
        const bool judged = s >= balanceWarmUpSteps;
        peaks.update(judged ? error : 0.0, integrator.maxSpeed());
        if (judged && !(error <= settings.run.balanceTolerance)) {
          std::ostringstream msg;
          msg << "the energy balance error (quadrature residuals included) reached " << error << " at step " << s
              << " (t = " << integrator.time()
              << " s), above 'Balance tolerance' = " << settings.run.balanceTolerance
              << " in Scene->Run: the run is unstable (" << scene.describeTimeStep()
              << ") or the scene is ill-posed; max speed "
              << peaks.maxSpeed << " m/s";
          throw RunError(msg.str());
        }
      }
      if (checkpointEvery > 0 && s % checkpointEvery == 0 && !last)
        output.time([&] {
          for (const auto& m : integrator.modules()) m->flushOutput();
          writeCheckpoint(directory.checkpointPath(), mesh, registry, s, integrator.time(), settings.checkpoint.keep,
                          scene.record());
        });
      const bool stopNow = options.stopAfterSteps >= 0 && s - firstStep >= options.stopAfterSteps;
      if (!last && (stopNow || (s % signalCheckEvery == 0 && stopRequested(comm)))) {
        for (const auto& m : integrator.modules()) m->flushOutput();
        writeCheckpoint(directory.checkpointPath(), mesh, registry, s, integrator.time(), settings.checkpoint.keep,
                        scene.record());
        if (root)
          std::cout << "\ninterrupted at step " << s << " (t = " << integrator.time()
                    << " s); checkpoint written, continue with --restart" << std::endl;
        return RunOutcome::Interrupted;
      }
      if (root && !quiet && settings.run.progressInterval > 0.0) {
        const auto now = Clock::now();
        if (std::chrono::duration<double>(now - lastProgress).count() >= settings.run.progressInterval || last) {
          lastProgress = now;
          const double wall = std::chrono::duration<double>(now - start).count();
          const double rate = (s - firstStep) / std::max(wall, 1e-9);
          std::cout << "t = " << std::scientific << std::setprecision(3) << integrator.time() << " s ("
                    << std::fixed << std::setprecision(0) << 100.0 * s / total << "%)  step " << s << "/" << total
                    << "  " << std::setprecision(0) << rate << " steps/s  ETA " << formatSeconds((total - s) / rate)
                    << std::endl;
        }
      }
    }
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();
    const EnergyLedger finalEnergy = integrator.energy();
    const double balance = EnergyLog::relativeBalanceError(finalEnergy, initialTotal);
    const double maxSpeed = integrator.maxSpeed();
    const long stepsRun = integrator.stepCount() - firstStep;
    const auto setup = setupPhases(scene, options);
    if (root)
      writeSummary(directory.workPath() + "/summary.json", scene, wall, stepsRun, balance, maxSpeed, peaks,
                   output.seconds, setup);
    directory.commit();
    if (root && !quiet) {
      std::cout << std::defaultfloat << std::setprecision(4) << "finished " << stepsRun << " steps in "
                << formatSeconds(wall) << " ("
                << (wall > 0 ? mesh.numGlobalElements() * stepsRun / wall : 0.0) << " element updates/s), energy "
                << "balance error " << balance << "; results in " << settings.output.directory << std::endl;
      double setupTotal = 0.0;
      std::ostringstream phases;
      for (const auto& [phase, seconds] : setup) {
        setupTotal += seconds;
        phases << (phases.tellp() > 0 ? ", " : "") << phase << " " << formatSeconds(seconds);
      }
      std::cout << "set-up " << formatSeconds(setupTotal) << " (" << phases.str() << "); of the time loop, output "
                << formatSeconds(output.seconds) << std::endl;
    }
    return RunOutcome::Finished;
  } catch (const RunError&) {
    // What the modules kept of their output is worth having to see how the run failed.
    for (const auto& m : integrator.modules()) {
      try {
        m->flushOutput();
      } catch (const std::exception&) {
      }
    }
    directory.fail();
    throw;
  }
}

}  // namespace fracas::driver
