// Parser throughput on a long valid stream with 1 % garbage bytes between frames.
// Prints one line per protocol: BENCH parse_<protocol>_MBps <value> MB/s
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "endurance_driver/protocol/copley.h"
#include "endurance_driver/protocol/mip.h"
#include "endurance_driver/protocol/pa500.h"
#include "endurance_driver/protocol/paroscientific.h"
#include "endurance_driver/protocol/pd0.h"
#include "endurance_driver/protocol/psimssb.h"
#include "endurance_driver/protocol/sonde.h"

namespace {

namespace proto = endurance_driver::protocol;
using Bytes = std::vector<std::uint8_t>;

constexpr std::size_t kStreamBytes = 4u << 20;  // [B] per protocol
constexpr double kGarbageFraction = 0.01;

// Concatenates frames from `make(i)` until kStreamBytes, inserting random garbage bytes
// between frames so that they make up kGarbageFraction of the stream.
template <typename Make>
Bytes buildStream(Make make) {
  std::mt19937 rng(7);
  Bytes out;
  double garbage_due = 0.0;
  for (int i = 0; out.size() < kStreamBytes; ++i) {
    const std::string f = make(i);
    out.insert(out.end(), f.begin(), f.end());
    garbage_due += f.size() * kGarbageFraction / (1.0 - kGarbageFraction);
    while (garbage_due >= 1.0) {
      out.push_back(static_cast<std::uint8_t>(rng()));
      garbage_due -= 1.0;
    }
  }
  return out;
}

std::string asString(const Bytes& b) { return std::string(b.begin(), b.end()); }

const Bytes& stream(const std::string& protocol) {
  static std::map<std::string, Bytes> cache;
  auto it = cache.find(protocol);
  if (it != cache.end()) {
    return it->second;
  }
  Bytes s;
  if (protocol == "mip") {
    s = buildStream([](int i) {
      proto::mip::AhrsSample a;
      a.has_accel = a.has_gyro = a.has_quaternion = a.has_internal_time = true;
      a.accel = {0.1, 0.2, -9.8};
      a.gyro = {0.01 * (i % 7), 0.0, 0.02};
      a.quaternion = {1, 0, 0, 0};
      a.internal_ticks = static_cast<std::uint32_t>(625 * i);
      return asString(proto::mip::encodeAhrs(a));
    });
  } else if (protocol == "pd0") {
    s = buildStream([](int i) {
      proto::pd0::Ensemble e;
      e.fixed.num_beams = 4;
      e.fixed.num_cells = 20;
      e.fixed.coord_transform = 0x1F;
      e.variable.ensemble_number = static_cast<std::uint32_t>(i);
      e.variable.has_time = true;
      e.variable.time = 1.7e9 + 0.2 * i;
      e.has_velocity = true;
      e.velocity.assign(20, {0.1, 0.2, 0.0, 0.01});
      e.has_bottom_track = true;
      e.bottom_track.range = {10.0, 10.1, 10.2, 10.3};
      e.bottom_track.velocity = {0.5, 0.0, 0.01, 0.001};
      return asString(proto::pd0::encodeEnsemble(e));
    });
  } else if (protocol == "paro") {
    s = buildStream([](int i) {
      proto::paro::PressureSample p;
      p.source = 1;
      p.pressure = 101325.0 + 10.0 * (i % 1000);
      return proto::paro::encodeReply(p, 4, false);
    });
  } else if (protocol == "psimssb") {
    s = buildStream([](int i) {
      proto::psimssb::UsblFix f;
      f.has_time = true;
      f.utc_time_of_day = 0.5 * (i % 100000);
      f.transponder = "B42";
      f.status_ok = true;
      f.x = 12.5;
      f.y = -140.25 + 0.01 * (i % 100);
      f.depth = 8.0;
      f.expected_accuracy = 3.5;
      f.add1 = NAN;
      f.add2 = NAN;
      return proto::psimssb::encode(f);
    });
  } else if (protocol == "pa500") {
    s = buildStream([](int i) { return proto::pa500::encode(0.5 + 0.001 * (i % 10000)); });
  } else if (protocol == "sonde") {
    const auto fmt = proto::sonde::SondeFormat::fromSpec(
        "unix_time,depth,conductivity,temperature,pressure,ph,orp:V,chlorophyll,turbidity,"
        "cdom,ambient_light");
    s = buildStream([fmt](int i) {
      proto::sonde::SondeSample x;
      x.has_time = true;
      x.time = 1.7e9 + 0.1 * i;
      x.depth = 3.0 + 0.001 * (i % 1000);
      x.conductivity = 0.05;
      x.temperature = 0.3;
      x.pressure = 130000.0;
      x.ph = 7.9;
      x.orp = 0.25;
      x.chlorophyll = 1.2;
      x.turbidity = 0.4;
      x.cdom = 3.1;
      x.ambient_light = 0.02;
      return proto::sonde::encode(x, fmt);
    });
  } else if (protocol == "copley") {
    s = buildStream([](int i) {
      proto::copley::Reply r;
      r.type = proto::copley::Reply::Type::kValue;
      r.value = 100000 + i;
      return proto::copley::encodeReply(r);
    });
  }
  return cache.emplace(protocol, std::move(s)).first->second;
}

constexpr std::size_t kChunk = 4096;  // [B] per feed(), like a serial read

template <typename Parser, typename Out>
void feedAll(Parser& parser, const Bytes& s, Out& out) {
  for (std::size_t i = 0; i < s.size(); i += kChunk) {
    parser.feed(s.data() + i, std::min(kChunk, s.size() - i), out);
    out.clear();
  }
}

void BM_mip(benchmark::State& st) {
  const Bytes& s = stream("mip");
  for (auto _ : st) {
    proto::mip::MipParser p;
    proto::mip::MipParser::Output out;
    for (std::size_t i = 0; i < s.size(); i += kChunk) {
      p.feed(s.data() + i, std::min(kChunk, s.size() - i), out);
      out.ahrs.clear();
      out.packets.clear();
    }
    benchmark::DoNotOptimize(p.stats().frames_ok);
  }
  st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations() * s.size()));
}

template <typename Parser, typename Msg>
void runAscii(benchmark::State& st, const char* name, const std::function<Parser()>& make) {
  const Bytes& s = stream(name);
  for (auto _ : st) {
    Parser p = make();
    std::vector<Msg> out;
    feedAll(p, s, out);
    benchmark::DoNotOptimize(p.stats().frames_ok);
  }
  st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations() * s.size()));
}

void BM_pd0(benchmark::State& st) {
  runAscii<proto::pd0::Pd0Parser, proto::pd0::Ensemble>(st, "pd0",
                                                        [] { return proto::pd0::Pd0Parser(); });
}
void BM_paro(benchmark::State& st) {
  runAscii<proto::paro::ParoParser, proto::paro::PressureSample>(
      st, "paro", [] { return proto::paro::ParoParser(proto::paro::Unit::kPa); });
}
void BM_psimssb(benchmark::State& st) {
  runAscii<proto::psimssb::PsimssbParser, proto::psimssb::UsblFix>(
      st, "psimssb", [] { return proto::psimssb::PsimssbParser(); });
}
void BM_pa500(benchmark::State& st) {
  runAscii<proto::pa500::Pa500Parser, proto::pa500::RangeSample>(
      st, "pa500", [] { return proto::pa500::Pa500Parser(); });
}
void BM_sonde(benchmark::State& st) {
  const auto fmt = proto::sonde::SondeFormat::fromSpec(
      "unix_time,depth,conductivity,temperature,pressure,ph,orp:V,chlorophyll,turbidity,cdom,"
      "ambient_light");
  runAscii<proto::sonde::SondeParser, proto::sonde::SondeSample>(
      st, "sonde", [fmt] { return proto::sonde::SondeParser(fmt); });
}
void BM_copley(benchmark::State& st) {
  runAscii<proto::copley::CopleyParser, proto::copley::Reply>(
      st, "copley", [] { return proto::copley::CopleyParser(); });
}

class BenchLineReporter : public benchmark::ConsoleReporter {
 public:
  // No colour codes: the BENCH lines must start at column 0 for `make bench`.
  BenchLineReporter() : benchmark::ConsoleReporter(benchmark::ConsoleReporter::OO_None) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      const auto it = r.counters.find("bytes_per_second");
      if (it == r.counters.end()) {
        continue;
      }
      std::string name = r.benchmark_name();
      name = name.substr(3);  // drop "BM_"
      lines_.push_back("BENCH parse_" + name + "_MBps " + std::to_string(it->second.value / 1e6) +
                       " MB/s");
    }
  }
  const std::vector<std::string>& lines() const { return lines_; }

 private:
  std::vector<std::string> lines_;
};

}  // namespace

BENCHMARK(BM_mip);
BENCHMARK(BM_pd0);
BENCHMARK(BM_paro);
BENCHMARK(BM_psimssb);
BENCHMARK(BM_pa500);
BENCHMARK(BM_sonde);
BENCHMARK(BM_copley);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  BenchLineReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  for (const auto& l : reporter.lines()) {
    std::printf("%s\n", l.c_str());
  }
  std::fflush(stdout);
  benchmark::Shutdown();
  return 0;
}
