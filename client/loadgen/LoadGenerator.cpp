#include "client/loadgen/LoadGenerator.h"

#include <signal.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <deque>
#include <fstream>
#include <memory>
#include <mutex>
#include <thread>

#include "common/problems/SceneLoader.h"

namespace rmpd {

namespace {

using Clock = std::chrono::steady_clock;

constexpr const char* kSceneName = "loadgen-open";
constexpr std::chrono::seconds kUploadTimeout{120};

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/** An open 10 m x 10 m map with one obstacle cell in a corner (an empty map would be a degenerate
 * distance transform): every straight segment between the query points below is free. */
SceneDescription openScene() {
  SceneDescription scene;
  scene.name = kSceneName;
  scene.space = SpaceKind::R2;
  scene.bitmap.width = 100;
  scene.bitmap.height = 100;
  scene.bitmap.cellSize = 0.1;
  scene.bitmap.occupied.assign(100 * 100, 0);
  scene.bitmap.occupied[100 * 100 - 1] = 1;
  scene.defaultQuery = Query{{2.0, 2.0}, {4.0, 3.0}};
  return scene;
}

}  // namespace

Percentiles Percentiles::of(std::vector<double> samples) {
  Percentiles p;
  if (samples.empty()) return p;
  std::sort(samples.begin(), samples.end());
  const auto rank = [&](double q) {
    const auto i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(samples.size()))) - 1;
    return samples[std::min(i, samples.size() - 1)];
  };
  p.p50 = rank(0.50);
  p.p99 = rank(0.99);
  p.max = samples.back();
  return p;
}

LoadGenerator::LoadGenerator(LoadOptions options) : options_(std::move(options)) {}

Client::Options LoadGenerator::clientOptions() const {
  return options_.client;
}

msg::PlanRequest LoadGenerator::trivialRequest(std::uint64_t seed) const {
  msg::PlanRequest request;
  request.scene = kSceneName;
  request.planner = options_.planner;
  // Vary the query a little so that no cache could answer it; every segment stays free.
  const double offset = static_cast<double>(seed % 100) * 0.02;
  request.start = {2.0 + offset, 2.0};
  request.goal = {4.0 + offset, 3.0};
  request.instances = 1;
  request.timeBudget = options_.requestBudget;
  request.seed = seed;
  request.postProcess = false;
  return request;
}

void LoadGenerator::uploadTrivialScene() {
  measureUpload(openScene());
}

double LoadGenerator::measureUpload(const SceneDescription& scene) {
  Client client(clientOptions());
  client.waitForServers(std::chrono::duration<double>(options_.client.discoveryTimeout));
  const std::uint64_t version = client.nextSceneVersion(scene.name);
  const auto start = Clock::now();
  client.putScene(scene, version);
  client.waitForScene(scene.name, version, kUploadTimeout);
  return millisecondsSince(start) / 1000.0;
}

OverheadFigures LoadGenerator::measureOverhead() {
  Client client(clientOptions());
  client.waitForServers(std::chrono::duration<double>(options_.client.discoveryTimeout));
  // Warm-up: the first requests pay for lazily created writers and matching on the server.
  for (int i = 0; i < 20; ++i) client.plan(trivialRequest(1000000 + i)).get();

  OverheadFigures figures;
  std::vector<double> overhead;
  std::vector<double> transport;
  std::vector<double> roundTrip;
  std::atomic<std::uint64_t> events{0};
  Client::FeedbackCallback onFeedback;
  if (options_.streamOverhead) onFeedback = [&events](const msg::PlanFeedback&) { events.fetch_add(1); };
  for (unsigned i = 0; i < options_.overheadRequests; ++i) {
    const auto start = Clock::now();
    const msg::PlanResult result = client.plan(trivialRequest(i), onFeedback).get();
    const double rtt = millisecondsSince(start);
    if (result.status != msg::PlanStatus::SOLVED) ++figures.notSolved;
    ++figures.statuses[msg::toString(result.status)];
    roundTrip.push_back(rtt);
    overhead.push_back(rtt - result.planningTime * 1000.0);
    transport.push_back(rtt - result.serverTime * 1000.0);
  }
  figures.requests = options_.overheadRequests;
  figures.feedbackEvents = events.load();
  figures.overhead = Percentiles::of(overhead);
  figures.transport = Percentiles::of(transport);
  figures.roundTrip = Percentiles::of(roundTrip);
  return figures;
}

ThroughputFigures LoadGenerator::measureThroughput(unsigned clients) {
  return closedLoop(clients, options_.throughputSeconds, [this](std::uint64_t i) { return trivialRequest(i); });
}

ThroughputFigures LoadGenerator::measureCpuBound() {
  measureUpload(builtinScene(options_.cpuScene));
  return closedLoop(options_.cpuClients, options_.cpuSeconds, [this](std::uint64_t i) {
    msg::PlanRequest request;
    request.scene = options_.cpuScene;
    request.instances = 1;
    request.timeBudget = 30.0;
    request.seed = i;
    return request;
  });
}

StreamingFigures LoadGenerator::measureStreaming() {
  const SceneDescription scene = loadScene(options_.streamScene);
  measureUpload(scene);
  Client client(clientOptions());
  client.waitForServers(std::chrono::duration<double>(options_.client.discoveryTimeout));
  StreamingFigures figures;
  for (unsigned i = 0; i < options_.streamRuns; ++i) {
    msg::PlanRequest request;
    request.scene = scene.name;
    request.instances = options_.streamInstances;
    request.timeBudget = options_.streamBudget;
    request.seed = 1000 + i;
    std::mutex mutex;
    double firstPath = -1.0;
    unsigned events = 0;
    const auto start = Clock::now();
    const msg::PlanResult result = client
                                       .plan(request,
                                             [&](const msg::PlanFeedback& feedback) {
                                               const std::lock_guard lock(mutex);
                                               ++events;
                                               if (firstPath < 0.0 && !feedback.path.empty())
                                                 firstPath = millisecondsSince(start) / 1000.0;
                                             })
                                       .get();
    const double total = millisecondsSince(start) / 1000.0;
    const std::lock_guard lock(mutex);
    ++figures.requests;
    if (result.status != msg::PlanStatus::SOLVED) continue;
    ++figures.solved;
    figures.result.push_back(total);
    figures.eventsPerRequest.push_back(events);
    if (firstPath >= 0.0) {
      ++figures.withPath;
      figures.firstPath.push_back(firstPath);
    }
  }
  return figures;
}

ThroughputFigures LoadGenerator::closedLoop(unsigned clients, double seconds,
                                            const std::function<msg::PlanRequest(std::uint64_t)>& make) {
  std::vector<std::unique_ptr<Client>> pool;
  for (unsigned c = 0; c < clients; ++c) {
    pool.push_back(std::make_unique<Client>(clientOptions()));
    pool.back()->waitForServers(std::chrono::duration<double>(options_.client.discoveryTimeout));
    pool.back()->plan(trivialRequest(c)).get();  // warm-up: writers and matching
  }
  std::atomic<std::uint64_t> answered{0};
  std::atomic<unsigned> notSolved{0};
  const auto start = Clock::now();
  const auto end = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  std::vector<std::thread> threads;
  for (unsigned c = 0; c < clients; ++c) {
    threads.emplace_back([&, c] {
      // Closed loop: one request in flight per client, as a robot waiting for its plan.
      for (std::uint64_t i = 0; Clock::now() < end; ++i) {
        const auto result = pool[c]->plan(make(c * 1000000 + i)).get();
        if (result.status != msg::PlanStatus::SOLVED) ++notSolved;
        ++answered;
      }
    });
  }
  for (auto& t : threads) t.join();
  ThroughputFigures figures;
  figures.clients = clients;
  figures.answered = answered.load();
  figures.seconds = millisecondsSince(start) / 1000.0;
  figures.requestsPerSecond = static_cast<double>(figures.answered) / figures.seconds;
  figures.notSolved = notSolved.load();
  return figures;
}

namespace {

/** VmRSS of process `pid` (0: this one) in MB, from /proc; 0 when it cannot be read. */
double residentMb(int pid) {
  std::ifstream status(pid > 0 ? "/proc/" + std::to_string(pid) + "/status" : std::string("/proc/self/status"));
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
  return 0.0;
}

}  // namespace

SoakFigures LoadGenerator::soak() {
  constexpr unsigned kClients = 4;
  std::vector<std::unique_ptr<Client>> pool;
  for (unsigned c = 0; c < kClients; ++c) {
    pool.push_back(std::make_unique<Client>(clientOptions()));
    pool.back()->waitForServers(std::chrono::duration<double>(options_.client.discoveryTimeout));
  }
  SoakFigures figures;
  std::mutex mutex;
  std::atomic<bool> done{false};
  const auto start = Clock::now();
  std::vector<std::thread> threads;
  for (unsigned c = 0; c < kClients; ++c) {
    threads.emplace_back([&, c] {
      Client& client = *pool[c];
      std::map<std::string, std::uint64_t> statuses;
      std::uint64_t sent = 0;
      std::uint64_t lost = 0;
      for (std::uint64_t i = 0; !done.load(); ++i, ++sent) {
        msg::PlanRequest request = trivialRequest(c * 1000000 + i);
        switch (i % 10) {
          case 7:
            request.timeBudget = -1.0;  // BAD_REQUEST
            break;
          case 8:
            request.scene = "loadgen-no-such-scene";  // UNKNOWN_SCENE
            break;
          default:
            break;
        }
        auto pending = client.submit(request);
        if (i % 10 == 9) client.cancel(pending.requestId);  // CANCELLED, or SOLVED if first
        try {
          ++statuses[msg::toString(pending.result.get().status)];
        } catch (const ServiceUnavailable&) {
          ++lost;
        }
      }
      std::lock_guard lock(mutex);
      figures.requests += sent;
      figures.lost += lost;
      for (const auto& [status, n] : statuses) figures.statuses[status] += n;
    });
  }
  const auto sampleEvery = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(std::max(options_.soakSampleSeconds, 0.1)));
  const auto end = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.soakSeconds));
  for (auto next = start; next <= end; next += sampleEvery) {
    std::this_thread::sleep_until(next);
    figures.samples.push_back(RssSample{std::chrono::duration<double>(Clock::now() - start).count(),
                                        options_.soakServerPid > 0 ? residentMb(options_.soakServerPid) : 0.0,
                                        residentMb(0)});
  }
  done = true;
  for (auto& t : threads) t.join();
  return figures;
}

IntegrityFigures LoadGenerator::checkIntegrity() {
  const unsigned clients = std::max(1u, options_.integrityClients);
  std::vector<std::unique_ptr<Client>> pool;
  for (unsigned c = 0; c < clients; ++c) {
    pool.push_back(std::make_unique<Client>(clientOptions()));
    pool.back()->waitForServers(std::chrono::duration<double>(options_.client.discoveryTimeout));
  }
  IntegrityFigures figures;
  const auto servedNow = [&] {
    // A status period and a half: every live server has written a status since the last answer.
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    std::map<std::string, std::uint64_t> served;
    for (const auto& status : pool.front()->servers()) served[status.serverId] = status.requestsServed;
    return served;
  };
  figures.servedBefore = servedNow();
  std::mutex mutex;
  const auto start = Clock::now();
  std::atomic<std::uint64_t> sentSoFar{0};
  std::atomic<bool> killDone{false};
  std::atomic<std::int64_t> killedAtNs{0};
  std::atomic<std::int64_t> firstReplannedNs{-1};
  const auto killThreshold = static_cast<std::uint64_t>(options_.killAt * options_.integrityRequests);
  const auto maybeKill = [&] {
    if (options_.killPid <= 0 || sentSoFar.fetch_add(1) + 1 < killThreshold || killDone.exchange(true)) return;
    killedAtNs = (Clock::now() - start).count();
    if (::kill(options_.killPid, SIGKILL) != 0) std::perror("rmpd-loadgen: kill");
  };
  std::vector<std::thread> threads;
  for (unsigned c = 0; c < clients; ++c) {
    const unsigned share =
        options_.integrityRequests / clients + (c < options_.integrityRequests % clients ? 1 : 0);
    threads.emplace_back([&, c, share] {
      Client& client = *pool[c];
      std::deque<Client::PendingPlan> inFlight;
      IntegrityFigures local;
      const auto settle = [&] {
        Client::PendingPlan pending = std::move(inFlight.front());
        inFlight.pop_front();
        try {
          const msg::PlanResult result = pending.result.get();
          if (result.requestId != pending.requestId || result.clientId != client.clientId())
            ++local.mismatched;
          ++local.answeredOnce;
          ++local.statuses[msg::toString(result.status)];
          ++local.servers[result.serverId];
          if (result.message.find("was lost before answering") != std::string::npos) {
            ++local.replanned;
            std::int64_t expected = -1;
            firstReplannedNs.compare_exchange_strong(expected, (Clock::now() - start).count());
          }
        } catch (const ServiceUnavailable&) {
          ++local.lost;
        }
      };
      for (unsigned i = 0; i < share; ++i) {
        if (inFlight.size() >= options_.integrityWindow) settle();
        inFlight.push_back(client.submit(trivialRequest(i)));
        ++local.sent;
        maybeKill();
      }
      while (!inFlight.empty()) settle();
      std::lock_guard lock(mutex);
      figures.sent += local.sent;
      figures.answeredOnce += local.answeredOnce;
      figures.lost += local.lost;
      figures.mismatched += local.mismatched;
      figures.replanned += local.replanned;
      for (const auto& [status, n] : local.statuses) figures.statuses[status] += n;
      for (const auto& [server, n] : local.servers) figures.servers[server] += n;
    });
  }
  for (auto& t : threads) t.join();
  figures.seconds = millisecondsSince(start) / 1000.0;
  if (killDone) {
    figures.killed = true;
    figures.killSecond = std::chrono::duration<double>(Clock::duration(killedAtNs.load())).count();
    if (firstReplannedNs >= 0)
      figures.firstReplannedAfter =
          std::chrono::duration<double>(Clock::duration(firstReplannedNs.load() - killedAtNs.load())).count();
  }
  // Duplicates arrive after their request's first answer: the wait for fresh statuses gives
  // stragglers time before they are counted.
  figures.servedAfter = servedNow();
  for (const auto& client : pool) {
    const auto stats = client->statistics();
    figures.duplicates += stats.duplicates + stats.late;
    figures.strays += stats.strays;
  }
  return figures;
}

}  // namespace rmpd
