#include "row/transport/network_config.hpp"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netinet/in.h>

#include <algorithm>
#include <cctype>
#include <memory>
#include <sstream>

namespace row::transport {
namespace {

using Kind = NetworkSettings::Kind;

Error bad(std::string message) { return Error{Status::invalid_argument, "--network: " + std::move(message)}; }

bool valid_interface(std::string_view name) {
  return !name.empty() && name.size() < IFNAMSIZ && std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '_' || c == '-';
  });
}

bool valid_ipv4(const std::string& address) {
  in_addr parsed{};
  return ::inet_pton(AF_INET, address.c_str(), &parsed) == 1;
}

/// Splits "BODY@NAME" into BODY and a checked interface name.
std::variant<std::string_view, Error> split_interface(std::string_view rest, std::string_view spec,
                                                      NetworkSettings& out) {
  const auto at = rest.rfind('@');
  if (at == std::string_view::npos) {
    return bad("'" + std::string(spec) + "' names no interface: add @NAME (the interface to use, e.g. @eth1)");
  }
  const std::string_view name = rest.substr(at + 1);
  if (!valid_interface(name)) return bad("'" + std::string(name) + "' is not an interface name");
  out.interface = std::string(name);
  return rest.substr(0, at);
}

std::vector<std::string> split_commas(std::string_view list) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const auto comma = list.find(',', start);
    out.emplace_back(list.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

// Across hosts, not the loopback file's timings (config/cyclonedds-loopback.xml: 20 ms heartbeats, 5 ms to 100 ms,
// AutoReschedNackDelay 200 ms, Cyclone's default receive buffers; the 10 ms NACK delay is the same here): with
// 100 participants every multicast heartbeat reaches every process and asks each for an ACKNACK, and while the
// fleet discovers itself nearly every writer has a reader that has not acknowledged yet. Measured on 2 cores
// (docs/archive/deployment-history.md, "What kept 100 vehicles from joining, measured"): the processes then spend their
// time on heartbeats and acknowledgements, their sockets overflow (6% of the datagrams dropped, each drop repaired
// again), and 100 vehicles never join. Slower heartbeats, larger receive buffers and a participant lease that outlasts
// a starved start (Cyclone's default is 10 s: a proxy participant whose announcements waited longer in a queue was
// deleted and discovered again, 5717 times in one run) are what made 100 vehicles join. A lost sample waits for the
// next heartbeat (up to 2 s) instead of 100 ms: a lockstep step takes longer then, the run stays the same.
constexpr const char* cyclone_internal = R"(    <Internal>
      <HeartbeatInterval min="50ms" minsched="200ms" max="2s">500ms</HeartbeatInterval>
      <NackDelay>10ms</NackDelay>
      <AutoReschedNackDelay>1s</AutoReschedNackDelay>
      <SocketReceiveBufferSize min="4MB"/>
    </Internal>
    <Tracing>
      <Verbosity>warning</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
)";

void fastdds_locator(std::ostringstream& x, const char* indent, const std::string& address, int port = 0) {
  x << indent << "<locator><udpv4><address>" << address << "</address>";
  if (port > 0) x << "<port>" << port << "</port>";
  x << "</udpv4></locator>\n";
}

}  // namespace

std::variant<NetworkSettings, Error> parse_network(std::string_view spec) {
  NetworkSettings out;
  if (spec == "loopback") return out;
  const auto colon = spec.find(':');
  const std::string_view kind = spec.substr(0, colon);
  const std::string_view rest = colon == std::string_view::npos ? std::string_view{} : spec.substr(colon + 1);
  if (kind == "interface") {
    if (!valid_interface(rest)) return bad("'" + std::string(rest) + "' is not an interface name");
    out.kind = Kind::interface;
    out.interface = std::string(rest);
    return out;
  }
  if (kind != "peers" && kind != "discovery-server") {
    return bad("'" + std::string(spec) +
               "' is none of loopback, interface:NAME, peers:ADDR[,ADDR...]@NAME, discovery-server:ADDR:PORT@NAME");
  }
  auto body = split_interface(rest, spec, out);
  if (auto* e = std::get_if<Error>(&body)) return *e;
  const std::string_view list = std::get<std::string_view>(body);
  if (kind == "peers") {
    out.kind = Kind::peers;
    out.peers = split_commas(list);
    for (const auto& p : out.peers) {
      if (!valid_ipv4(p)) return bad("peer '" + p + "' is not an IPv4 address");
    }
    return out;
  }
  out.kind = Kind::discovery_server;
  const auto port_colon = list.rfind(':');
  if (port_colon == std::string_view::npos) return bad("'" + std::string(spec) + "' names no port: ADDR:PORT@NAME");
  out.server_address = std::string(list.substr(0, port_colon));
  if (!valid_ipv4(out.server_address)) return bad("server '" + out.server_address + "' is not an IPv4 address");
  const std::string port(list.substr(port_colon + 1));
  const bool digits = !port.empty() && port.size() <= 5 &&
                      std::all_of(port.begin(), port.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (!digits || std::stoi(port) < 1 || std::stoi(port) > 65535) {
    return bad("server port '" + port + "' is not in 1..65535");
  }
  out.server_port = static_cast<std::uint16_t>(std::stoi(port));
  return out;
}

std::string to_string(const NetworkSettings& s) {
  switch (s.kind) {
    case Kind::loopback: return "loopback";
    case Kind::interface: return "interface:" + s.interface;
    case Kind::peers: {
      std::string out = "peers:";
      for (std::size_t i = 0; i < s.peers.size(); ++i) out += (i ? "," : "") + s.peers[i];
      return out + "@" + s.interface;
    }
    case Kind::discovery_server:
      return "discovery-server:" + s.server_address + ":" + std::to_string(s.server_port) + "@" + s.interface;
  }
  return "loopback";
}

std::optional<std::string> interface_ipv4(const std::string& interface) {
  ifaddrs* list = nullptr;
  if (::getifaddrs(&list) != 0) return std::nullopt;
  const std::unique_ptr<ifaddrs, decltype(&::freeifaddrs)> owner(list, &::freeifaddrs);
  for (const ifaddrs* a = list; a != nullptr; a = a->ifa_next) {
    if (a->ifa_addr == nullptr || a->ifa_addr->sa_family != AF_INET || interface != a->ifa_name) continue;
    char text[INET_ADDRSTRLEN] = {};
    const auto* in = reinterpret_cast<const sockaddr_in*>(a->ifa_addr);
    if (::inet_ntop(AF_INET, &in->sin_addr, text, sizeof text) != nullptr) return std::string(text);
  }
  return std::nullopt;
}

std::variant<std::string, Error> cyclonedds_network_xml(const NetworkSettings& s) {
  if (s.kind == Kind::loopback) return std::string{};
  if (s.kind == Kind::discovery_server) {
    return bad(
        "cyclonedds has no discovery server (a Fast DDS protocol); without multicast use "
        "peers:ADDR,ADDR,...@" +
        s.interface + " (unicast discovery of every host)");
  }
  const bool multicast = s.kind == Kind::interface;
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<!-- Generated by row (--network " << to_string(s) << "): docs/deployment.md -->\n"
    << "<CycloneDDS xmlns=\"https://cdds.io/config\">\n"
    << "  <Domain id=\"any\">\n"
    << "    <General>\n"
    << "      <Interfaces>\n"
    << "        <NetworkInterface name=\"" << s.interface << "\"" << (multicast ? " multicast=\"true\"" : "") << "/>\n"
    << "      </Interfaces>\n"
    << "      <AllowMulticast>" << (multicast ? "true" : "false") << "</AllowMulticast>\n";
  if (multicast) {
    // One link: a multicast packet never passes a router. Processes on one host hear each other's multicast.
    x << "      <EnableMulticastLoopback>true</EnableMulticastLoopback>\n"
      << "      <MulticastTimeToLive>1</MulticastTimeToLive>\n";
  }
  x << "    </General>\n"
    << "    <Discovery>\n";
  if (multicast) {
    x << "      <ParticipantIndex>none</ParticipantIndex>\n";
  } else {
    // Unicast discovery: each process takes a free index, and every peer is probed at the ports of the indices.
    x << "      <ParticipantIndex>auto</ParticipantIndex>\n"
      << "      <MaxAutoParticipantIndex>" << peer_participants_per_host - 1 << "</MaxAutoParticipantIndex>\n"
      << "      <Peers>\n";
    for (const auto& p : s.peers) x << "        <Peer address=\"" << p << "\"/>\n";
    x << "      </Peers>\n";
  }
  x << "      <LeaseDuration>" << std::chrono::duration_cast<std::chrono::seconds>(network_participant_lease).count()
    << "s</LeaseDuration>\n"
    << "      <SPDPInterval>1s</SPDPInterval>\n"
    << "    </Discovery>\n"
    << cyclone_internal << "  </Domain>\n"
    << "</CycloneDDS>\n";
  return x.str();
}

std::variant<std::string, Error> fastdds_network_xml(const NetworkSettings& s, const InterfaceAddress& address_of) {
  if (s.kind == Kind::loopback) return std::string{};
  const auto own = address_of ? address_of(s.interface) : std::nullopt;
  if (!own) {
    return bad("fastdds: interface '" + s.interface + "' has no IPv4 address (Fast DDS 2.9 whitelists addresses)");
  }
  const int range = s.kind == Kind::peers ? peer_participants_per_host : 4;
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<!-- Generated by row (--network " << to_string(s) << "): docs/deployment.md -->\n"
    << "<dds xmlns=\"http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles\">\n"
    << "  <profiles>\n"
    << "    <transport_descriptors>\n"
    << "      <transport_descriptor>\n"
    << "        <transport_id>row_udpv4</transport_id>\n"
    << "        <type>UDPv4</type>\n"
    << "        <interfaceWhiteList><address>" << *own << "</address></interfaceWhiteList>\n"
    << "        <maxInitialPeersRange>" << range << "</maxInitialPeersRange>\n"
    << "      </transport_descriptor>\n"
    << "    </transport_descriptors>\n"
    << "    <participant profile_name=\"row_participant\">\n"
    << "      <rtps>\n"
    << "        <useBuiltinTransports>false</useBuiltinTransports>\n"
    << "        <userTransports><transport_id>row_udpv4</transport_id></userTransports>\n"
    << "        <ignore_non_matching_locators>true</ignore_non_matching_locators>\n"
    << "        <builtin>\n";
  if (s.kind == Kind::discovery_server) {
    // The GUID prefix `fastdds discovery -i 0` takes: "DS", the id 0, "_EPROSIMA".
    x << "          <discovery_config>\n"
      << "            <discoveryProtocol>CLIENT</discoveryProtocol>\n"
      << "            <discoveryServersList>\n"
      << "              <RemoteServer prefix=\"44.53.00.5f.45.50.52.4f.53.49.4d.41\">\n"
      << "                <metatrafficUnicastLocatorList>\n";
    fastdds_locator(x, "                  ", s.server_address, s.server_port);
    x << "                </metatrafficUnicastLocatorList>\n"
      << "              </RemoteServer>\n"
      << "            </discoveryServersList>\n"
      << "          </discovery_config>\n";
  }
  x << "          <metatrafficUnicastLocatorList>\n";
  fastdds_locator(x, "            ", *own);
  x << "          </metatrafficUnicastLocatorList>\n";
  if (s.kind == Kind::interface) {
    x << "          <metatrafficMulticastLocatorList>\n";
    fastdds_locator(x, "            ", "239.255.0.1");
    x << "          </metatrafficMulticastLocatorList>\n"
      << "          <initialPeersList>\n";
    fastdds_locator(x, "            ", "239.255.0.1");
    x << "          </initialPeersList>\n";
  } else if (s.kind == Kind::peers) {
    x << "          <initialPeersList>\n";
    for (const auto& p : s.peers) fastdds_locator(x, "            ", p);
    x << "          </initialPeersList>\n";
  }
  x << "        </builtin>\n"
    << "        <defaultUnicastLocatorList>\n";
  fastdds_locator(x, "          ", *own);
  x << "        </defaultUnicastLocatorList>\n"
    << "      </rtps>\n"
    << "    </participant>\n"
    << "  </profiles>\n"
    << "</dds>\n";
  return x.str();
}

std::optional<Error> use_network(const NetworkSettings& settings, std::string_view vendor, BackendConfig& config,
                                 const InterfaceAddress& address_of) {
  if (settings.kind == Kind::loopback || vendor == "inproc") return std::nullopt;
  if (!config.vendor_config_file.empty()) {
    return bad("give either --network or a vendor XML file ('" + config.vendor_config_file + "'), not both");
  }
  std::variant<std::string, Error> xml = bad("no vendor '" + std::string(vendor) + "' (cyclonedds or fastdds)");
  if (vendor == "cyclonedds") xml = cyclonedds_network_xml(settings);
  if (vendor == "fastdds") xml = fastdds_network_xml(settings, address_of);
  if (auto* e = std::get_if<Error>(&xml)) return *e;
  config.vendor_config_text = std::get<std::string>(std::move(xml));
  config.liveliness_lease = std::max(config.liveliness_lease, network_liveliness_lease);
  return std::nullopt;
}

}  // namespace row::transport
