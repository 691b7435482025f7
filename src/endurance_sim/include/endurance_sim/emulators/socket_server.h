#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace endurance_sim {
namespace emulators {

// TCP server on 127.0.0.1:port that sends a device's byte stream to every connected client, as
// a serial-to-Ethernet converter in front of an instrument would. Non-blocking: poll() accepts
// new clients and reads (and keeps) what clients sent; send() drops a client whose socket fails
// or whose send buffer is full. Not thread-safe: call from one thread.
class TcpServer {
 public:
  explicit TcpServer(int port);
  ~TcpServer();
  TcpServer(const TcpServer&) = delete;
  TcpServer& operator=(const TcpServer&) = delete;

  // Opens the listening socket; returns false with `error` set (port in use...).
  bool open(std::string* error);
  void close();  // closes the listening socket and every client
  bool isOpen() const { return listen_fd_ >= 0; }

  // Accepts pending clients and reads their bytes into `received` (appended).
  void poll(std::vector<std::uint8_t>* received = nullptr);
  void send(const std::uint8_t* data, std::size_t n);
  void send(const std::string& s) {
    send(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
  }
  void send(const std::vector<std::uint8_t>& v) { send(v.data(), v.size()); }

  std::size_t clients() const { return clients_.size(); }
  int port() const { return port_; }
  std::uint64_t bytesSent() const { return bytes_sent_; }

 private:
  int port_;
  int listen_fd_ = -1;
  std::vector<int> clients_;
  std::uint64_t bytes_sent_ = 0;
};

// UDP datagrams to 127.0.0.1:port (the USBL's NMEA output).
class UdpSender {
 public:
  explicit UdpSender(int port);
  ~UdpSender();
  UdpSender(const UdpSender&) = delete;
  UdpSender& operator=(const UdpSender&) = delete;
  bool open(std::string* error);
  void close();
  bool send(const std::string& datagram);
  bool isOpen() const { return fd_ >= 0; }

 private:
  int port_;
  int fd_ = -1;
};

}  // namespace emulators
}  // namespace endurance_sim
