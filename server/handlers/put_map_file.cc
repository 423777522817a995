#include <map>
#include <string>
#include <vector>

#include "core/io/map_file.h"
#include "server/handlers/handlers.h"
#include "server/handlers/store_map.h"
#include "server/handlers/unary.h"
#include "server/storage/map_name.h"
#include "wire/map_convert.h"

namespace psoloc {

// The map file(s) the robot sent, parsed by the reader `psoloc map put` uses
// (core/io/map_file.h). Nothing is read from the server's disk: an image is looked
// up among the request's by the YAML's `image:` value as written.
grpc::ServerUnaryReactor* handle_put_map_file(ServiceContext& ctx,
                                              grpc::CallbackServerContext* call,
                                              const v1::PutMapFileRequest* request,
                                              v1::PutMapFileResponse* response) {
  return run_unary(ctx.pool, call, [&ctx, request, response]() -> grpc::Status {
    if (Status s = validate_map_name(request->name()); !s.ok()) return invalid_argument(s.error());
    const std::string yaml_name =
        request->yaml().path().empty() ? "map.yaml" : request->yaml().path();
    std::map<std::string, const std::string*> images;
    for (int i = 0; i < request->images_size(); ++i) {
      images[request->images(i).path()] = &request->images(i).content();
    }
    std::vector<std::string> missing;
    const MapImageReader read_image =
        [&](const std::filesystem::path& image) -> std::optional<std::string> {
      const auto found = images.find(image.string());
      if (found == images.end()) {
        missing.push_back(image.string());
        return std::nullopt;
      }
      return *found->second;
    };
    Result<Map> map = parse_map(request->yaml().content(), yaml_name, {}, read_image);
    if (!map.ok() && !missing.empty()) {
      for (const std::string& name : missing) response->add_needs_images(name);
      return grpc::Status::OK;
    }
    if (!map.ok()) return invalid_argument(map.error());
    bool replaced = false;
    grpc::Status s =
        store_map(ctx, to_proto(*map, request->name()), response->mutable_info(), &replaced);
    response->set_replaced(replaced);
    return s;
  });
}

}  // namespace psoloc
