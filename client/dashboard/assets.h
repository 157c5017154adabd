#pragma once

#include <string_view>

namespace microdex::dashboard {

/// The page, its script and its style sheet, embedded at build time from
/// client/dashboard/assets/ (so that the dashboard serves everything itself).
extern const std::string_view kIndexHtml;
extern const std::string_view kAppJs;
extern const std::string_view kAppCss;

}  // namespace microdex::dashboard
