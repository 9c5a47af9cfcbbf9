# row::security: the key material of a secure fleet (DDS Security, docs/security.md): the governance and
# permissions documents and the openssl commands that make the CA, certificates and signatures. It runs no process:
# the caller runs the commands (row security init).
add_library(row_security STATIC key_material.cpp)
add_library(row::security ALIAS row_security)
target_link_libraries(row_security PUBLIC row::protocol)
row_set_warnings(row_security)
