#pragma once
/// @file
/// @brief The key material of a secure fleet (DDS Security, docs/security.md): a CA (EC prime256v1), a certificate
/// and key per identity, the governance and a permissions document per identity, each signed by the CA (S/MIME).
/// The documents are made here; the openssl commands are composed here and run by the caller's OpensslRunner, so
/// that the library starts no process itself (`row security init` runs them, tests/security checks the result).
///
///   DIR/ca_cert.pem, ca_key.pem            the CA (identity CA and permissions CA at once); keep ca_key.pem offline
///   DIR/governance.xml, governance.p7s     who may join and what is protected, and its signed form
///   DIR/<id>/cert.pem, key.pem             the identity of vehicle <id> (subject CN=<id>,O=row,C=NL)
///   DIR/<id>/permissions.xml, .p7s         <id> may publish only in partition <id> (and s<k>.<id>, its road
///                                          segments' state), subscribe everywhere

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace row::security {

/// The DDS domains the documents cover: 0..230. The transport accepts up to 232, but Cyclone DDS 0.10.2 refuses a
/// governance or permissions file naming a domain id above 230 ("Can not parse governance file").
inline constexpr int max_domain = 230;
/// Certificates and permissions are valid this long.
inline constexpr int validity_days = 3650;

/// @return the certificate subject of an identity as DDS Security compares it (RFC 2253 order, no spaces after
///         commas: Cyclone DDS rejects "CN=car1, O=row, C=NL").
std::string subject_name(const std::string& id);

/// @return the governance document: only authenticated participants of this CA may join; discovery, liveliness,
///         metadata and data encrypted, every RTPS message signed.
std::string governance_xml();

/// @return the permissions of identity `id`, valid from a day before `now` for validity_days: publish every row
///         topic in partition `id` only (and in `s*.id`, the road-segment partitions of its state); subscribe to
///         every topic in every partition; deny the rest.
std::string permissions_xml(const std::string& id, std::chrono::system_clock::time_point now);

/// Runs `openssl args...` with its output appended to `log`. @return an error message, or empty on success.
using OpensslRunner =
    std::function<std::string(const std::vector<std::string>& args, const std::filesystem::path& log)>;

/// @brief Makes every file of `dir` (an existing, empty directory) for `ids`, the documents dated by `now`.
/// @return an error message, or empty. Keys are written readable by their owner only.
std::string make_key_material(const std::filesystem::path& dir, const std::vector<std::string>& ids,
                              std::chrono::system_clock::time_point now, const OpensslRunner& openssl);

}  // namespace row::security
