#include "server/bind_error.h"

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>

namespace psoloc {

std::string bind_failure_reason(const HostPort& address) {
  using tcp = boost::asio::ip::tcp;
  boost::asio::io_context io;
  boost::system::error_code ec;
  tcp::resolver resolver(io);
  const auto endpoints =
      resolver.resolve(address.host, std::to_string(address.port),
                       tcp::resolver::passive | tcp::resolver::numeric_service, ec);
  if (ec || endpoints.empty()) return "cannot resolve '" + address.host + "': " + ec.message();
  for (const auto& entry : endpoints) {
    tcp::acceptor acceptor(io);
    acceptor.open(entry.endpoint().protocol(), ec);
    // SO_REUSEADDR as gRPC sets it, so a port in TIME_WAIT is not reported as taken.
    if (!ec) acceptor.set_option(tcp::acceptor::reuse_address(true), ec);
    if (!ec) acceptor.bind(entry.endpoint(), ec);
    if (ec) return ec.message();
  }
  return "";
}

}  // namespace psoloc
