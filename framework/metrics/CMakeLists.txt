# Images, their I/O, and how wrong a visibility image is.
find_package(PNG REQUIRED)

add_library(shadowlab_metrics STATIC
    atomic_file.cpp
    data_picture.cpp
    image_io.cpp
    png_raw.cpp
    visibility_error.cpp
    difference_image.cpp
    temporal.cpp
    flip.cpp
)
target_include_directories(shadowlab_metrics PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(shadowlab_metrics PUBLIC cxx_std_20)
# Imported targets: their headers are SYSTEM, so -Wall -Wextra stays about our code. Private:
# no public header includes OpenEXR or libpng.
target_link_libraries(shadowlab_metrics PRIVATE OpenEXR::OpenEXR PNG::PNG)
# visibility_error.h includes nlohmann/json_fwd.hpp (toJson), so JSON is public.
target_link_libraries(shadowlab_metrics PUBLIC nlohmann_json::nlohmann_json)
