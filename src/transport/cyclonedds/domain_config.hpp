#pragma once
/// @file
/// @brief Which Cyclone configuration XML a backend's domain gets.

#include <string>
#include <variant>

#include "row/transport/backend.hpp"

namespace row::transport::cyclonedds {

/// The text of config/cyclonedds-loopback.xml, embedded at build time (row_embed_file).
extern const char* const default_config_xml;

/// @brief Picks the XML for dds_create_domain: config.vendor_config_text when set (network_config.hpp), else the
/// embedded loopback-only default when config.vendor_config_file is empty, otherwise that file's text. The
/// CYCLONEDDS_URI environment variable plays no part: Cyclone ignores it for a domain created with an explicit
/// configuration.
/// @return the XML; or Error{invalid_argument} when the file cannot be read or holds only white space (Cyclone
///         would then silently fall back to its defaults, which use every interface). Allocates; thread-safe.
std::variant<std::string, Error> domain_config_xml(const BackendConfig& config);

}  // namespace row::transport::cyclonedds
