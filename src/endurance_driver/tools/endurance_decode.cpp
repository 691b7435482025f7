// endurance_decode: decodes a raw device capture (or the endurance_msgs/RawData messages of
// one topic of a bag, device -> host direction) to JSON lines (one message per line, SI
// units) on stdout; error counters on stderr. Exit 0 on success, 1 on bad arguments,
// 2 on an unreadable file.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <endurance_msgs/RawData.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <sys/stat.h>

#include "json_decoder.h"

namespace {

void usage() {
  std::cerr << "usage: endurance_decode --protocol {mip,pd0,paro,psimssb,pa500,sonde,copley} "
               "[--paro-unit U] [--sonde-columns SPEC] [--sonde-delimiter C] "
               "[--sonde-hydrolab] [--pa500-min M] [--pa500-max M] FILE\n"
               "       endurance_decode --protocol P [options] --bag BAG --topic RAW_TOPIC\n";
}

bool parseDoubleArg(const char* text, double* out) {
  char* end = nullptr;
  *out = std::strtod(text, &end);
  return end != text && *end == '\0';
}

void printCounters(const endurance_driver::protocol::ParserStats& s) {
  std::cerr << "frames_ok=" << s.frames_ok << " checksum_failures=" << s.checksum_failures
            << " resyncs=" << s.resyncs << " bytes_discarded=" << s.bytes_discarded
            << " truncated=" << s.truncated << " malformed=" << s.malformed << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  using endurance_driver::protocol::DecoderOptions;
  std::string protocol;
  std::string file;
  std::string bag;
  std::string topic;
  DecoderOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto next = [&](const char* name) -> const char* {
      if (i + 1 >= argc) {
        std::cerr << "endurance_decode: " << name << " needs a value\n";
        return nullptr;
      }
      return argv[++i];
    };
    const char* v = nullptr;
    if (arg == "--protocol") {
      if ((v = next("--protocol")) == nullptr) return 1;
      protocol = v;
    } else if (arg == "--bag") {
      if ((v = next("--bag")) == nullptr) return 1;
      bag = v;
    } else if (arg == "--topic") {
      if ((v = next("--topic")) == nullptr) return 1;
      topic = v;
    } else if (arg == "--paro-unit") {
      if ((v = next("--paro-unit")) == nullptr) return 1;
      options.paro_unit = v;
    } else if (arg == "--sonde-columns") {
      if ((v = next("--sonde-columns")) == nullptr) return 1;
      options.sonde_columns = v;
    } else if (arg == "--sonde-delimiter") {
      if ((v = next("--sonde-delimiter")) == nullptr) return 1;
      if (std::strlen(v) != 1) {
        std::cerr << "endurance_decode: --sonde-delimiter must be one character\n";
        return 1;
      }
      options.sonde_delimiter = v[0];
    } else if (arg == "--sonde-hydrolab") {
      options.sonde_hydrolab = true;
      options.sonde_delimiter = ' ';
    } else if (arg == "--pa500-min" || arg == "--pa500-max") {
      if ((v = next(arg.c_str())) == nullptr) return 1;
      double x = 0;
      if (!parseDoubleArg(v, &x)) {
        std::cerr << "endurance_decode: " << arg << " must be a number of metres\n";
        return 1;
      }
      (arg == "--pa500-min" ? options.pa500_min_range : options.pa500_max_range) = x;
    } else if (arg == "-h" || arg == "--help") {
      usage();
      return 0;
    } else if (!arg.empty() && arg[0] == '-') {
      std::cerr << "endurance_decode: unknown option " << arg << "\n";
      usage();
      return 1;
    } else {
      file = arg;
    }
  }
  if (protocol.empty() || (file.empty() == bag.empty()) || (!bag.empty() && topic.empty())) {
    usage();
    return 1;
  }
  std::unique_ptr<endurance_driver::protocol::JsonDecoder> decoder;
  try {
    decoder = endurance_driver::protocol::makeJsonDecoder(protocol, options);
  } catch (const std::exception& e) {
    std::cerr << "endurance_decode: " << e.what() << "\n";
    return 1;
  }
  if (!bag.empty()) {
    try {
      rosbag::Bag b(bag, rosbag::bagmode::Read);
      rosbag::View view(b, rosbag::TopicQuery(topic));
      std::size_t messages = 0;
      for (const rosbag::MessageInstance& m : view) {
        const auto raw = m.instantiate<endurance_msgs::RawData>();
        if (raw == nullptr) {
          std::cerr << "endurance_decode: topic '" << topic << "' is not endurance_msgs/RawData\n";
          return 1;
        }
        if (raw->direction != endurance_msgs::RawData::DIRECTION_IN) {
          continue;
        }
        ++messages;
        decoder->feed(raw->data.data(), raw->data.size(), std::cout);
      }
      if (messages == 0) {
        std::cerr << "endurance_decode: no device->host RawData on '" << topic << "' in " << bag
                  << "\n";
      }
    } catch (const std::exception& e) {
      std::cerr << "endurance_decode: cannot read bag '" << bag << "': " << e.what() << "\n";
      return 2;
    }
    decoder->finish(std::cout);
    printCounters(decoder->stats());
    return 0;
  }
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0 || S_ISDIR(st.st_mode)) {
    std::cerr << "endurance_decode: cannot open '" << file
              << "': " << (S_ISDIR(st.st_mode) ? "is a directory" : std::strerror(errno)) << "\n";
    return 2;
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    std::cerr << "endurance_decode: cannot open '" << file << "': " << std::strerror(errno) << "\n";
    return 2;
  }
  std::vector<char> chunk(65536);
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    const std::streamsize got = in.gcount();
    if (got > 0) {
      decoder->feed(reinterpret_cast<const std::uint8_t*>(chunk.data()),
                    static_cast<std::size_t>(got), std::cout);
    }
  }
  if (in.bad()) {
    std::cerr << "endurance_decode: read error on '" << file << "'\n";
    return 2;
  }
  decoder->finish(std::cout);
  printCounters(decoder->stats());
  return 0;
}
