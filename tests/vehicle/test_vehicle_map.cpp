/// @file
/// @brief VehicleMap: the sorted-vector map behind Perception. It must behave as the std::map it replaced:
/// iteration in ascending id order whatever the insertion order, lookups, insertion by operator[], erase.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <stdexcept>
#include <string>

#include "row/vehicle/vehicle_map.hpp"

namespace row {
namespace {

TEST(VehicleMap, IteratesInAscendingIdOrderWhateverTheInsertionOrder) {
  VehicleMap<int> m;
  m["t10"] = 10;
  m["ego"] = 0;
  m["t2"] = 2;
  m["f2"] = 3;
  std::vector<std::string> ids;
  for (const auto& [id, value] : m) ids.push_back(id);
  EXPECT_EQ(ids, (std::vector<std::string>{"ego", "f2", "t10", "t2"}));  // byte-wise, as std::map<std::string>
  EXPECT_EQ(m.size(), 4U);
}

TEST(VehicleMap, OperatorBracketInsertsValueInitialisedOnceAndThenFinds) {
  VehicleMap<int> m;
  EXPECT_EQ(m["a"], 0);
  m["a"] = 5;
  EXPECT_EQ(m["a"], 5);
  EXPECT_EQ(m.size(), 1U);
}

TEST(VehicleMap, FindCountAtAndEraseOfPresentAndAbsentIds) {
  VehicleMap<int> m;
  m["b"] = 2;
  m["d"] = 4;
  ASSERT_NE(m.find("b"), m.end());
  EXPECT_EQ(m.find("b")->second, 2);
  EXPECT_EQ(m.find("c"), m.end());  // between two present ids
  EXPECT_EQ(m.find("e"), m.end());  // past the last
  EXPECT_EQ(m.find("a"), m.end());  // before the first
  EXPECT_EQ(m.count("d"), 1U);
  EXPECT_EQ(m.count("c"), 0U);
  EXPECT_EQ(m.at("d"), 4);
  EXPECT_THROW(static_cast<void>(m.at("c")), std::out_of_range);
  EXPECT_EQ(m.erase("c"), 0U);
  EXPECT_EQ(m.erase("b"), 1U);
  EXPECT_EQ(m.find("b"), m.end());
  EXPECT_EQ(m.size(), 1U);
  m.clear();
  EXPECT_TRUE(m.empty());
}

TEST(VehicleMap, AgreesWithStdMapOnARandomSequenceOfOperations) {
  VehicleMap<int> flat;
  std::map<VehicleId, int> tree;
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> id(0, 40);
  std::uniform_int_distribution<int> op(0, 2);
  for (int i = 0; i < 2000; ++i) {
    const VehicleId key = "v" + std::to_string(id(rng));
    switch (op(rng)) {
      case 0:
        flat[key] = i;
        tree[key] = i;
        break;
      case 1: EXPECT_EQ(flat.erase(key), tree.erase(key)); break;
      default: EXPECT_EQ(flat.count(key), tree.count(key)); break;
    }
  }
  ASSERT_EQ(flat.size(), tree.size());
  auto t = tree.begin();
  for (const auto& [key, value] : flat) {
    EXPECT_EQ(key, t->first);
    EXPECT_EQ(value, t->second);
    ++t;
  }
}

}  // namespace
}  // namespace row
