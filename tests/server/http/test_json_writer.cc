#include "server/http/json_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace psoloc {
namespace {

TEST(JsonWriter, PlacesCommasAndNestsContainers) {
  JsonWriter w;
  w.begin_object().field("a", 1).key("b").begin_array().value(true).value(false).null().end_array();
  w.key("c").begin_object().end_object().key("d").begin_array().end_array().end_object();
  EXPECT_EQ(w.str(), R"({"a":1,"b":[true,false,null],"c":{},"d":[]})");
}

TEST(JsonWriter, EscapesStringsAndKeysPerRfc8259) {
  JsonWriter w;
  w.begin_object().field("k\"ey", std::string("q\" b\\ n\n r\r t\t \x01 \x1f é")).end_object();
  EXPECT_EQ(w.str(), "{\"k\\\"ey\":\"q\\\" b\\\\ n\\n r\\r t\\t \\u0001 \\u001f é\"}");
  EXPECT_EQ(json_quote("a\"b"), "\"a\\\"b\"");
}

TEST(JsonWriter, WritesNumbersCompactlyAndNonFiniteAsNull) {
  JsonWriter w(6);
  w.begin_array()
      .value(1.5)
      .value(0.1 + 0.2)
      .value(-0.0)
      .value(2.0)
      .value(1e-9)
      .value(-1234567.25)
      .value(std::numeric_limits<double>::quiet_NaN())
      .value(std::numeric_limits<double>::infinity())
      .value(1e300)
      .value(3.14159265, 3)
      .value(int64_t{-7})
      .value(uint64_t{18446744073709551615ULL})
      .end_array();
  EXPECT_EQ(w.str(),
            "[1.5,0.3,0,2,0,-1234567.25,null,null,1.0000000000000001e+300,3.142,-7,"
            "18446744073709551615]");
}

TEST(JsonWriter, RawInsertsAValueWithItsComma) {
  JsonWriter w;
  w.begin_array().value(1).raw(R"({"x":2})").end_array();
  EXPECT_EQ(w.str(), R"([1,{"x":2}])");
}

}  // namespace
}  // namespace psoloc
