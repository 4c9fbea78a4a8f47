// Placeholder translation unit until the first widget lands (GUI issue).
namespace aerotri::widgets {
int WidgetsLibraryVersion() {
  return 1;
}
}  // namespace aerotri::widgets
