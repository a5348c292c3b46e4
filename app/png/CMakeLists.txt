# The PNG encoder alone (libpng's simplified API): raw 8-bit rows to a file. Used by the map
# writers (app/maps) and the run pictures (app/render), so neither includes the other.
find_package(PNG REQUIRED)  # libpng-dev
add_library(fastnav_png STATIC src/png_pixels.cpp)
add_library(fastnav::png ALIAS fastnav_png)
target_include_directories(fastnav_png PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fastnav_png PRIVATE PNG::PNG fastnav_warnings)
