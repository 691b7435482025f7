// Multi-parameter sonde -> endurance_msgs/SondeSample on sonde/sample. Column order from the
// `columns` parameter (see protocol/sonde.h for the spec syntax).
#include <endurance_msgs/SondeSample.h>
#include <pluginlib/class_list_macros.hpp>

#include <cmath>
#include <stdexcept>

#include "endurance_driver/nodelets/driver_nodelet.h"
#include "endurance_driver/protocol/sonde.h"

namespace endurance_driver {

class SondeDevice : public DriverNodelet {
 protected:
  std::string protocol() const override { return "sonde"; }
  std::string defaultFrameId() const override { return "sonde_link"; }
  double defaultExpectedRate() const override { return 10.0; }

  void configure(ros::NodeHandle& nh, endurance_common::ParamReader& params) override {
    const std::string columns =
        params.text("columns",
                    "unix_time,depth:m,conductivity:S/m,temperature:degC,pressure:Pa,ph,"
                    "orp:V,chlorophyll,turbidity,cdom,ambient_light");
    const std::string delimiter = params.text("delimiter", ",");
    if (delimiter.size() != 1) {
      throw std::invalid_argument("parameter ~delimiter must be one character (' ' = blanks)");
    }
    try {
      parser_ = std::make_unique<protocol::sonde::SondeParser>(
          protocol::sonde::SondeFormat::fromSpec(columns, delimiter[0]));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("parameter ~columns: ") + e.what());
    }
    atmospheric_ = params.number("atmospheric_pressure", 101325.0, 50000.0, 120000.0, "Pa");
    density_ = params.number("water_density", 1000.0, 900.0, 1100.0, "kg/m^3");
    pub_ = nh.advertise<endurance_msgs::SondeSample>("sonde/sample", 100);
  }

  void handleBytes(const std::uint8_t* data, std::size_t n, const ros::Time& arrival) override {
    std::vector<protocol::sonde::SondeSample> out;
    parser_->feed(data, n, out);
    for (const auto& s : out) {
      endurance_msgs::SondeSample msg;
      msg.header.stamp = validityStamp(s.has_time, s.time, arrival);
      msg.header.frame_id = frame_id_;
      msg.arrival_time = arrival;
      msg.sequence = sequence_++;
      msg.conductivity = s.conductivity;
      msg.temperature = s.temperature;
      msg.pressure = s.pressure;
      msg.ph = s.ph;
      msg.orp = s.orp;
      msg.chlorophyll = s.chlorophyll;
      msg.turbidity = s.turbidity;
      msg.cdom = s.cdom;
      msg.ambient_light = s.ambient_light;
      msg.salinity = s.salinity;
      // Depth from the sonde when it prints one, else from its absolute pressure.
      msg.depth = std::isfinite(s.depth)      ? s.depth
                  : std::isfinite(s.pressure) ? (s.pressure - atmospheric_) / (density_ * 9.81)
                                              : s.depth;
      pub_.publish(msg);
      frameDecoded(arrival);
    }
  }

  protocol::ParserStats parserStats() const override {
    return parser_ ? parser_->stats() : protocol::ParserStats{};
  }

 private:
  std::unique_ptr<protocol::sonde::SondeParser> parser_;
  ros::Publisher pub_;
  std::uint32_t sequence_ = 0;
  double atmospheric_ = 101325.0;  // [Pa]
  double density_ = 1000.0;        // [kg/m^3]
};

/// The nodelet class (nodelet_plugins.xml: endurance_driver/sonde).
using SondeNodelet = DriverPlugin<SondeDevice>;

}  // namespace endurance_driver

PLUGINLIB_EXPORT_CLASS(endurance_driver::SondeNodelet, nodelet::Nodelet)
