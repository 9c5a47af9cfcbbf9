// The key material of a secure fleet (key_material.hpp): the documents and the openssl commands that make the rest.
#include "row/security/key_material.hpp"

#include <sys/stat.h>

#include <ctime>
#include <fstream>
#include <sstream>

#include "row/protocol/messages.hpp"

namespace row::security {

namespace fs = std::filesystem;

std::string subject_name(const std::string& id) { return "CN=" + id + ",O=row,C=NL"; }

namespace {

/// @return the certificate subject of an identity as openssl's -subj wants it (no spaces anywhere).
std::string subject_arg(const std::string& id) { return "/C=NL/O=row/CN=" + id; }

/// @return `t` as the xs:dateTime the permissions schema wants, UTC.
std::string date_time(std::chrono::system_clock::time_point t) {
  const std::time_t s = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&s, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &tm);
  return text;
}

}  // namespace

std::string governance_xml() {
  std::ostringstream x;
  x << R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- row fleet governance (docs/security.md): only authenticated participants of this CA may join; discovery,
     liveliness, metadata and data are encrypted, every RTPS message is signed. Made by `row security init`. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id_range><min>0</min><max>)"
    << max_domain << R"(</max></id_range></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>SIGN</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
  return x.str();
}

std::string permissions_xml(const std::string& id, std::chrono::system_clock::time_point now) {
  using namespace std::chrono;
  std::ostringstream x;
  x << R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- Permissions of )"
    << id << R"( (docs/security.md): it may write only in the partition of its own id (or s<k>.<id>), so it cannot
     publish a state, request or response in another vehicle's name; it may read every partition. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name=")"
    << id << R"(">
      <subject_name>)"
    << subject_name(id) << R"(</subject_name>
      <validity>
        <not_before>)"
    << date_time(now - hours{24}) << R"(</not_before>
        <not_after>)"
    << date_time(now + hours{24 * validity_days}) << R"(</not_after>
      </validity>
      <allow_rule>
        <domains><id_range><min>0</min><max>)"
    << max_domain << R"(</max></id_range></domains>
        <publish>
          <topics>
)";
  for (std::size_t t = 0; t < topic_count; ++t) {
    x << "            <topic>" << topic_name(static_cast<Topic>(t)) << "</topic>\n";
  }
  x << R"(          </topics>
          <partitions><partition>)"
    << id << R"(</partition><partition>s*.)" << id << R"(</partition></partitions>
        </publish>
        <subscribe>
          <topics><topic>*</topic></topics>
          <partitions><partition>*</partition></partitions>
        </subscribe>
      </allow_rule>
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)";
  return x.str();
}

namespace {

bool write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::trunc);
  out << text;
  return static_cast<bool>(out);
}

}  // namespace

std::string make_key_material(const fs::path& dir, const std::vector<std::string>& ids,
                              std::chrono::system_clock::time_point now, const OpensslRunner& openssl) {
  std::error_code ec;
  ::chmod(dir.c_str(), 0700);
  const fs::path log = dir / ".openssl.log";
  const std::string ca_key = (dir / "ca_key.pem").string();
  const std::string ca_cert = (dir / "ca_cert.pem").string();
  const std::string days = std::to_string(validity_days);
  const mode_t old_mask = ::umask(077);  // keys readable by their owner only
  std::string why;
  auto run = [&](const std::vector<std::string>& args) {
    if (why.empty()) why = openssl(args, log);
    return why.empty();
  };
  auto sign = [&](const fs::path& xml, const fs::path& p7s) {
    return run(
        {"smime", "-sign", "-text", "-in", xml.string(), "-out", p7s.string(), "-signer", ca_cert, "-inkey", ca_key});
  };
  run({"genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-out", ca_key});
  run({"req", "-x509", "-new", "-key", ca_key, "-sha256", "-days", days, "-subj", subject_arg("row_ca"), "-out",
       ca_cert});
  if (why.empty() && !write_file(dir / "governance.xml", governance_xml())) why = "cannot write governance.xml";
  sign(dir / "governance.xml", dir / "governance.p7s");
  int serial = 1;
  for (const auto& id : ids) {
    if (!why.empty()) break;
    const fs::path d = dir / id;
    fs::create_directories(d, ec);
    if (ec) {
      why = "cannot create " + d.string();
      break;
    }
    const std::string key = (d / "key.pem").string();
    const std::string csr = (d / "cert.csr").string();
    run({"genpkey", "-algorithm", "EC", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-out", key});
    run({"req", "-new", "-key", key, "-subj", subject_arg(id), "-out", csr});
    run({"x509", "-req", "-in", csr, "-CA", ca_cert, "-CAkey", ca_key, "-set_serial", std::to_string(++serial), "-days",
         days, "-sha256", "-out", (d / "cert.pem").string()});
    fs::remove(csr, ec);
    if (why.empty() && !write_file(d / "permissions.xml", permissions_xml(id, now))) why = "cannot write permissions";
    sign(d / "permissions.xml", d / "permissions.p7s");
  }
  ::umask(old_mask);
  if (why.empty()) fs::remove(log, ec);
  return why;
}

}  // namespace row::security
