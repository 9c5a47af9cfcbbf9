#pragma once
/// @file
/// @brief A fastddsgen type support whose (de)serialisation never throws into Fast DDS.
///
/// The code fastddsgen 2.3.0 generates catches only NotEnoughMemoryException in serialize/deserialize and nothing
/// in getKey. Two inputs from outside then terminate the process from a Fast DDS receive thread: a sample whose
/// boolean octet is neither 0 nor 1 (fastcdr throws BadParamException) and a key string longer than 255 characters
/// without a transmitted key hash (getKey overflows its fixed key buffer). GuardedType turns every fastcdr
/// exception into the failure result Fast DDS already handles: the sample is dropped.

#include <fastcdr/exceptions/Exception.h>
#include <fastdds/rtps/common/InstanceHandle.h>
#include <fastdds/rtps/common/SerializedPayload.h>

namespace row::transport::fastdds {

/// `Generated` is one of the PubSubType classes fastddsgen writes (row::wire::VehicleStatePubSubType, ...).
template <typename Generated>
class GuardedType final : public Generated {
 public:
  /// @return false (the write fails) instead of throwing when the sample does not fit.
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    try {
      return Generated::serialize(data, payload);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
  }

  /// @return false (the sample is dropped) instead of throwing on malformed bytes.
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return Generated::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
  }

  /// @return false (the sample is dropped) instead of throwing when the key does not fit the key buffer.
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool force_md5 = false) override {
    try {
      return Generated::getKey(data, handle, force_md5);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
  }
};

}  // namespace row::transport::fastdds
