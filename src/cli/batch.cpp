#include "batch.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "rotkey/io/format.hpp"
#include "rotkey/io/gltf.hpp"

extern char** environ;

namespace rotkey::cli {
namespace {

// Makes a subcommand of `batch` take many inputs instead of one.
void takeManyInputs(CLI::App* sub, std::vector<std::string>& inputs) {
  sub->remove_option(sub->get_option("input"));
  sub->add_option("inputs", inputs, "Input files")->required();
  sub->get_option("-o")->description("Output folder (created if missing); each input writes <stem>.<ext> there");
  sub->get_option("--to")->description("Format of every output: json, gltf, glb (default: each input's own, glb for BVH)");
  sub->get_option("--from")->description("Input format of every input: json, gltf, glb, bvh, fbx (default: each one's extension)");
  const std::string example = sub->get_name() == "resample" ? "rotkey batch resample -o out/ --fps 30 --tolerance 0.1 a.bvh b.glb"
                                                             : "rotkey batch convert -o out/ --to glb a.bvh b.bvh c.json";
  setExamples(*sub, {example},
              "Every option of rotkey " + sub->get_name() + ", for every input; -o names a folder.");
}

// The arguments after the batch subcommand's name, less the inputs, -o, --report (each worker
// gets its own) and batch's own -j.
std::vector<std::string> forwardedArguments(int argc, char** argv, const std::string& command,
                                            const std::vector<std::string>& inputs) {
  std::vector<std::string> out;
  int at = 1;
  while (at < argc && std::string(argv[at]) != command) ++at;
  for (++at; at < argc; ++at) {
    const std::string a = argv[at];
    if (a == "-o" || a == "--output" || a == "-j" || a == "--jobs" || a == "--report") {
      ++at;
      continue;
    }
    if (a.rfind("--output=", 0) == 0 || a.rfind("--jobs=", 0) == 0 || a.rfind("--report=", 0) == 0 ||
        (a.rfind("-o", 0) == 0 && a.size() > 2 && a[2] != '-') ||
        (a.rfind("-j", 0) == 0 && a.size() > 2)) {
      continue;
    }
    if (std::find(inputs.begin(), inputs.end(), a) != inputs.end()) continue;
    out.push_back(a);
  }
  return out;
}

struct Job {
  std::string input, output;
  std::string report;  // the worker's report, in the batch's own temporary folder
  pid_t pid = -1;
  int messages_fd = -1;
  int exit_code = 0;
  std::string messages;
};

std::string readAll(int fd) {
  std::string out;
  ::lseek(fd, 0, SEEK_SET);
  char buffer[4096];
  for (ssize_t n; (n = ::read(fd, buffer, sizeof buffer)) > 0;) out.append(buffer, static_cast<size_t>(n));
  return out;
}

// Refuses (kOutputFailed) any output or the report naming a file some input reads or another
// output writes, as one command would, across the inputs: their buffers too.
Status checkJobPaths(const std::vector<Job>& jobs, bool embed, const std::string& report) {
  std::vector<io::NamedPath> reads, writes;
  for (const Job& job : jobs) {
    const std::string owner = "the input " + job.input;
    reads.push_back({job.input, owner, owner});
    const Result<io::Format> format = io::resolveFormat(job.input, "", "--from");
    if (format.ok() && (format.value() == io::Format::kGltf || format.value() == io::Format::kGlb)) {
      for (io::NamedPath& file : io::externalFilesOf(job.input, format.value() == io::Format::kGlb, owner)) reads.push_back(std::move(file));
    }
  }
  for (const Job& job : jobs) {
    const Result<io::Format> format = io::resolveFormat(job.output, "", "--to");
    const std::vector<io::NamedPath> own{{job.input, "the input " + job.input, "the input " + job.input}};
    addWrites(writes, job.output, format.ok() ? format.value() : io::Format::kGlb, embed, "the output", &own);
  }
  if (!report.empty()) addWrites(writes, report, io::Format::kJson, false, "--report", nullptr);
  return io::checkNothingWrittenIsRead(reads, writes);
}

// One report of every worker's channels, each naming its input: {"channels": [...]}, one
// channel per line, as resample's, and the largest "max_world_error" where they give one.
// Workers that failed wrote none.
std::string mergedReport(const std::vector<Job>& jobs) {
  using json = nlohmann::ordered_json;
  std::string out = "{\"channels\": [";
  size_t count = 0;
  std::optional<json> world;
  for (const Job& job : jobs) {
    std::ifstream file(job.report, std::ios::binary);
    if (!file) continue;
    const json report = json::parse(file, nullptr, false);
    if (!report.is_object() || !report.contains("channels") || !report["channels"].is_array()) continue;
    if (report.contains("max_world_error") && report["max_world_error"].is_number() &&
        (!world || report["max_world_error"].get<double>() > world->get<double>())) {
      world = report["max_world_error"];
    }
    for (const json& channel : report["channels"]) {
      json named = json::object();
      named["input"] = job.input;
      for (const auto& item : channel.items()) named[item.key()] = item.value();
      out += (count++ > 0 ? ",\n  " : "\n  ") + named.dump();
    }
  }
  out += count == 0 ? "]" : "\n]";
  if (world) out += ", \"max_world_error\": " + world->dump();
  return out + "}\n";
}

}  // namespace

void setupBatch(CLI::App& app, BatchOptions& options) {
  CLI::App* batch = app.add_subcommand("batch",
                                       "Run convert or resample on many inputs in parallel: one output per input in a folder,\n"
                                       "messages in input order, a summary, and the exit code of the worst input.");
  setExamples(*batch,
              {"rotkey batch resample -j 4 --fps 30 --tolerance 0.1 --to glb -o out/ mocap/*.bvh", "rotkey batch convert --to json -o keys/ *.glb"},
              std::string(kReadsFormats) + "; each input writes FOLDER/<stem>.<ext>.");
  batch->add_option("-j,--jobs", options.jobs, "Parallel workers (default: one per core)")->check(CLI::PositiveNumber);
  batch->require_subcommand(1);
  setupConvert(*batch, options.convert);
  setupResample(*batch, options.resample);
  takeManyInputs(batch->get_subcommand("convert"), options.inputs);
  takeManyInputs(batch->get_subcommand("resample"), options.inputs);
}

namespace {

// One job an input: its output in the folder, named as the input with the output's extension.
// Errors: kUsage for two inputs that would write the same output.
Result<std::vector<Job>> plannedJobs(const std::vector<std::string>& inputs, const std::string& folder, const std::string& to) {
  std::vector<Job> jobs;
  std::map<std::string, std::string> claimed;
  for (const std::string& input : inputs) {
    const std::filesystem::path path(input);
    std::string extension = to;
    if (extension.empty()) {
      extension = path.extension().string();
      if (!extension.empty()) extension.erase(0, 1);
      const std::optional<io::Format> named = io::formatFromName(extension);
      if (named == io::Format::kBvh || named == io::Format::kFbx) extension = "glb";  // input only
    }
    const std::string output = (std::filesystem::path(folder) / (path.stem().string() + "." + extension)).string();
    auto [it, inserted] = claimed.emplace(output, input);
    if (!inserted) return Status{Code::kUsage, "", "inputs " + it->second + " and " + input + " would both write " + output};
    Job job;
    job.input = input;
    job.output = output;
    jobs.push_back(job);
  }
  return jobs;
}

// Starts `job`'s worker, this executable with `args`, its messages into a temporary file.
// False when it could not be started (the job then says so).
bool startWorker(Job& job, std::vector<std::string> args) {
  std::vector<char*> raw;
  for (std::string& a : args) raw.push_back(a.data());
  raw.push_back(nullptr);
  FILE* messages = std::tmpfile();
  job.messages_fd = messages ? ::dup(fileno(messages)) : -1;
  if (messages) std::fclose(messages);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (job.messages_fd >= 0) posix_spawn_file_actions_adddup2(&actions, job.messages_fd, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  const int spawned = posix_spawn(&job.pid, "/proc/self/exe", &actions, nullptr, raw.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned == 0) return true;
  job.exit_code = static_cast<int>(Code::kOutputFailed);
  job.messages = "rotkey: error: cannot start a worker process\n";
  return false;
}

// Runs every job in at most `workers` processes at once: `command` with the forwarded
// arguments; each job gets its exit code and messages. `progress`: a line on the terminal.
void runJobs(std::vector<Job>& jobs, size_t workers, const std::string& command, const std::vector<std::string>& forwarded,
             const CommonOptions& common, bool progress) {
  size_t next = 0, running = 0, done = 0;
  std::map<pid_t, size_t> by_pid;
  while (done < jobs.size()) {
    while (running < workers && next < jobs.size()) {
      Job& job = jobs[next];
      std::vector<std::string> args = {"rotkey"};
      if (common.quiet) args.push_back("-q");
      if (common.verbose) args.push_back("-v");
      args.insert(args.end(), {command, job.input, "-o", job.output});
      if (!job.report.empty()) args.insert(args.end(), {"--report", job.report});
      args.insert(args.end(), forwarded.begin(), forwarded.end());
      if (startWorker(job, std::move(args))) {
        by_pid[job.pid] = next;
        ++running;
      } else {
        ++done;
      }
      ++next;
    }
    if (running == 0) continue;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) break;
    auto it = by_pid.find(pid);
    if (it == by_pid.end()) continue;
    Job& job = jobs[it->second];
    job.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : static_cast<int>(Code::kOutputFailed);
    if (job.messages_fd >= 0) {
      job.messages = readAll(job.messages_fd);
      ::close(job.messages_fd);
    }
    --running;
    ++done;
    if (progress) std::cerr << "\r[" << done << "/" << jobs.size() << "] " << job.input << "\x1b[K" << std::flush;
  }
  if (progress) std::cerr << "\r\x1b[K";
}

}  // namespace

int runBatch(const BatchOptions& options, const CommonOptions& common, const CLI::App& app, int argc, char** argv) {
  const CLI::App* batch = app.get_subcommand("batch");
  const bool convert = batch->got_subcommand("convert");
  const std::string command = convert ? "convert" : "resample";
  const std::string folder = convert ? options.convert.output : options.resample.output;
  const std::string to = convert ? options.convert.to : options.resample.to;
  const std::string report = convert ? std::string() : options.resample.report;
  const bool embed = convert ? options.convert.embed : options.resample.embed;

  if (!to.empty()) {
    const std::optional<io::Format> format = io::formatFromName(to);
    if (!format) return reportError("", {Code::kUsage, "", "--to " + to + ": unknown format (use json, gltf or glb)"});
    if (*format == io::Format::kBvh || *format == io::Format::kFbx) {
      return reportError("", {Code::kUsage, "", std::string("rotkey reads ") + (*format == io::Format::kBvh ? "BVH" : "FBX") + " but does not write it (use json, gltf or glb)"});
    }
  }
  Result<std::vector<Job>> planned = plannedJobs(options.inputs, folder, to);
  if (!planned.ok()) return reportError("", planned.status());
  std::vector<Job>& jobs = planned.value();
  if (Status aliased = checkJobPaths(jobs, embed, report); !aliased.ok()) return reportError("", aliased);

  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (!std::filesystem::is_directory(folder)) return reportError("", {Code::kOutputFailed, "", "cannot create the output folder " + folder});
  // Each worker writes its report into a folder of the batch's own, merged into one at the end.
  std::string reports;
  if (!report.empty()) {
    std::string pattern = (std::filesystem::temp_directory_path() / "rotkey-batch-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) return reportError("", {Code::kOutputFailed, "", "cannot create a temporary folder for the reports"});
    reports = pattern;
    for (size_t n = 0; n < jobs.size(); ++n) jobs[n].report = reports + "/" + std::to_string(n) + ".json";
  }

  const size_t workers = options.jobs > 0 ? static_cast<size_t>(options.jobs) : std::max(1u, std::thread::hardware_concurrency());
  runJobs(jobs, workers, command, forwardedArguments(argc, argv, command, options.inputs), common, !common.quiet && ::isatty(STDERR_FILENO));

  int worst = 0;
  size_t failed = 0;
  for (const Job& job : jobs) {
    std::cerr << job.messages;
    worst = std::max(worst, job.exit_code);
    failed += job.exit_code != 0;
  }
  if (!reports.empty()) {
    const std::string merged = mergedReport(jobs);
    std::filesystem::remove_all(reports, error);
    if (Status written = io::writeOutputs({{report, merged}}); !written.ok()) {
      reportError("", written);
      worst = std::max(worst, static_cast<int>(Code::kOutputFailed));
    }
  }
  if (!common.quiet || failed) {
    std::cerr << "rotkey: batch " << command << ": " << jobs.size() << " inputs, " << jobs.size() - failed << " written";
    if (failed) std::cerr << ", " << failed << " failed";
    std::cerr << " (exit " << worst << ")\n";
  }
  return worst;
}

}  // namespace rotkey::cli
