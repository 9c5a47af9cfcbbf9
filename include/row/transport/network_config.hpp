#pragma once
/// @file
/// @brief The `--network` setting: which network a participant uses to reach the others, turned into the vendor's
/// XML so that nobody edits one by hand (docs/deployment.md).
///
/// One spec, the same for both vendors:
///
///     loopback                          this host only: the shipped config/*-loopback.xml (the default everywhere)
///     interface:NAME                    the interface NAME, discovery by multicast (SPDP on 239.255.0.1)
///     peers:ADDR[,ADDR...]@NAME         unicast discovery of the hosts ADDR... (list every host, this one too),
///                                       no multicast at all, on the interface NAME
///     discovery-server:ADDR:PORT@NAME   Fast DDS: a client of the discovery server `fastdds discovery -i 0 -l ADDR
///                                       -p PORT`, on the interface NAME; Cyclone DDS has none and refuses it
///
/// Addresses are IPv4, dotted. A participant never picks an interface by itself: every spec but loopback names one,
/// so that no packet leaves by an interface nobody chose (this machine's eth0).
///
/// Usage:
/// @code
///   auto settings = row::transport::parse_network("interface:rowmh-a0");
///   row::transport::BackendConfig config;
///   if (auto e = row::transport::use_network(std::get<NetworkSettings>(settings), "cyclonedds", config)) { ... }
///   // config.vendor_config_text now holds the XML; Transport::open("cyclonedds", config)
/// @endcode

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "row/transport/backend.hpp"
#include "row/transport/status.hpp"

namespace row::transport {

/// A parsed `--network` spec.
struct NetworkSettings {
  enum class Kind { loopback, interface, peers, discovery_server };
  Kind kind = Kind::loopback;
  std::string interface;           ///< every kind but loopback: the one interface used
  std::vector<std::string> peers;  ///< peers: the hosts' IPv4 addresses, in the order given
  std::string server_address;      ///< discovery_server: the server's IPv4 address
  std::uint16_t server_port = 0;   ///< discovery_server: its UDP port
};

/// Participant indices (Cyclone) and participant ids (Fast DDS) probed at each peer address in `peers` mode: at
/// most this many row processes per host and domain. Every SPDP announcement goes to each of these ports of each
/// peer, so the number is a bound, not a wish.
inline constexpr int peer_participants_per_host = 64;

/// Across hosts (every spec but loopback), the least liveliness lease of a vehicle's state writer
/// (BackendConfig::liveliness_lease, 1 s by default). With 1 s, every participant asserts its writers' liveliness to
/// every other about once a second (Cyclone: a reliable ParticipantMessageData sample, acknowledged by each of the
/// others), and a process that waits a second for a core has its writers declared not alive; measured with 100
/// vehicles on 2 cores, that alone kept the fleet from joining (docs/deployment.md). A lockstep fleet notices a
/// lost vehicle by its missing step reports (--loss-bound), not by liveliness; a real-time vehicle across hosts
/// learns that a peer is gone after this lease.
inline constexpr std::chrono::milliseconds network_liveliness_lease{30000};
/// Across hosts, Cyclone's participant lease (Discovery/LeaseDuration; its default is 10 s): a participant that
/// announced nothing for this long is forgotten with all its endpoints. Longer than any wait for a core in a large
/// fleet's start-up; a process killed is forgotten by DDS this much later (row's own bounds notice it first).
inline constexpr std::chrono::milliseconds network_participant_lease{60000};

/// @brief Parses a spec (grammar above). Pure; allocates.
/// @return the settings, or Error{invalid_argument} naming what is wrong (an unknown kind, an interface name that
///         is empty, longer than 15 characters or holds characters other than letters, digits and `._-`, an address
///         that is not dotted IPv4, a port outside 1..65535, a missing `@NAME`).
std::variant<NetworkSettings, Error> parse_network(std::string_view spec);

/// @return the spec that parse_network() turns into `settings` again.
std::string to_string(const NetworkSettings& settings);

/// Looks up an interface's IPv4 address; std::nullopt when it has none (or does not exist).
using InterfaceAddress = std::function<std::optional<std::string>(const std::string& interface)>;

/// @brief The first IPv4 address of `interface` on this host (getifaddrs), or std::nullopt. Thread-safe.
std::optional<std::string> interface_ipv4(const std::string& interface);

/// @brief The Cyclone DDS configuration for `settings`: heartbeats of 500 ms (50 ms to 2 s), 4 MB socket receive
/// buffers (the host's net.core.rmem_max must allow them) and a participant lease of network_participant_lease,
/// not the loopback file's timings (network_config.cpp says why).
/// @return the XML; "" for loopback (the shipped default applies); Error{invalid_argument} for discovery_server.
///         Pure; allocates.
std::variant<std::string, Error> cyclonedds_network_xml(const NetworkSettings& settings);

/// @brief The Fast DDS configuration for `settings`: a profile "row_participant" with one UDPv4 transport
/// whitelisted to the interface's address (Fast DDS 2.9 whitelists addresses, not names), as
/// config/fastdds-loopback.xml does for 127.0.0.1.
/// @param address_of how to find the interface's address (interface_ipv4 on a real host; a table in tests).
/// @return the XML; "" for loopback; Error{invalid_argument} when the interface has no IPv4 address. Allocates.
std::variant<std::string, Error> fastdds_network_xml(const NetworkSettings& settings,
                                                     const InterfaceAddress& address_of = interface_ipv4);

/// @brief Sets `config.vendor_config_text` to the XML of `settings` for `vendor` ("cyclonedds" or "fastdds";
/// nothing to do for "inproc" and for loopback), and raises `config.liveliness_lease` to at least
/// network_liveliness_lease.
/// @return std::nullopt, or the Error of the generator; Error{invalid_argument} as well when `config` already names
///         a vendor_config_file (a file of one's own and a generated network are two answers to one question).
std::optional<Error> use_network(const NetworkSettings& settings, std::string_view vendor, BackendConfig& config,
                                 const InterfaceAddress& address_of = interface_ipv4);

}  // namespace row::transport
