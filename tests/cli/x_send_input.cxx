// cloudlayer_x_send_input: sends key presses and mouse drags to an X window, as a user would, for
// the cli test of `sim_demo view`'s event handling (the path from X events through VTK's
// interactor to the key map; --keys skips that path).
//   cloudlayer_x_send_input WINDOW_NAME_PREFIX ITEM...
// Waits (up to 30 s) for a top-level window whose name starts with the prefix, then per ITEM:
//   key:KEYSYM[:MS]     press KEYSYM (an X keysym name: w, bracketright, Escape), hold it MS
//                       milliseconds (default 100), release it;
//   drag:DX:DY          left-button drag by (DX, DY) pixels (x right, y down as X counts);
//   sleep:MS            wait.
// Events are sent with XSendEvent (no XTest extension needed); a drag also moves the pointer
// (XWarpPointer), whose position VTK reads on motion. Exit 0 when all were sent, 1 when
// the window never appeared, 2 for bad arguments.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>

#include <X11/Xlib.h>
#include <X11/Xutil.h>

namespace
{
Window findWindow(Display* display, Window root, const std::string& prefix)
{
  char* name = nullptr;
  if (XFetchName(display, root, &name) && name)
  {
    const bool match = std::strncmp(name, prefix.c_str(), prefix.size()) == 0;
    XFree(name);
    if (match)
    {
      return root;
    }
  }
  Window rootReturn = 0;
  Window parent = 0;
  Window* children = nullptr;
  unsigned count = 0;
  if (!XQueryTree(display, root, &rootReturn, &parent, &children, &count))
  {
    return 0;
  }
  Window found = 0;
  for (unsigned i = 0; i < count && !found; ++i)
  {
    found = findWindow(display, children[i], prefix);
  }
  if (children)
  {
    XFree(children);
  }
  return found;
}

// The window may go away under the last event (Escape closes it): not an error of ours.
int ignoreXError(Display*, XErrorEvent*)
{
  return 0;
}

void sleepMs(int ms)
{
  std::this_thread::sleep_for(std::chrono::milliseconds(ms));
}

void sendKey(Display* display, Window window, KeySym sym, bool press)
{
  XKeyEvent e{};
  e.type = press ? KeyPress : KeyRelease;
  e.display = display;
  e.window = window;
  e.root = DefaultRootWindow(display);
  e.subwindow = None;
  e.time = CurrentTime;
  e.same_screen = True;
  e.keycode = XKeysymToKeycode(display, sym);
  XSendEvent(display, window, True, press ? KeyPressMask : KeyReleaseMask,
    reinterpret_cast<XEvent*>(&e));
  XFlush(display);
}

void sendButton(Display* display, Window window, bool press, int x, int y)
{
  XButtonEvent e{};
  e.type = press ? ButtonPress : ButtonRelease;
  e.display = display;
  e.window = window;
  e.root = DefaultRootWindow(display);
  e.time = CurrentTime;
  e.x = x;
  e.y = y;
  e.button = Button1;
  e.same_screen = True;
  e.state = press ? 0 : Button1Mask;
  XSendEvent(display, window, True, press ? ButtonPressMask : ButtonReleaseMask,
    reinterpret_cast<XEvent*>(&e));
  XFlush(display);
}

// VTK's interactor reads the pointer's position with XQueryPointer on a motion event (not the
// event's own x, y): the pointer itself is moved there first.
void sendMotion(Display* display, Window window, int x, int y)
{
  XWarpPointer(display, None, window, 0, 0, 0, 0, x, y);
  XMotionEvent e{};
  e.type = MotionNotify;
  e.display = display;
  e.window = window;
  e.root = DefaultRootWindow(display);
  e.time = CurrentTime;
  e.x = x;
  e.y = y;
  e.state = Button1Mask;
  e.same_screen = True;
  XSendEvent(display, window, True, PointerMotionMask | Button1MotionMask,
    reinterpret_cast<XEvent*>(&e));
  XFlush(display);
}
} // namespace

int main(int argc, char** argv)
{
  if (argc < 3)
  {
    std::fprintf(stderr, "usage: cloudlayer_x_send_input WINDOW_NAME_PREFIX ITEM...\n");
    return 2;
  }
  Display* display = XOpenDisplay(nullptr);
  if (!display)
  {
    std::fprintf(stderr, "cannot open the X display\n");
    return 1;
  }
  XSetErrorHandler(ignoreXError);
  Window window = 0;
  for (int i = 0; i < 300 && !window; ++i)
  {
    window = findWindow(display, DefaultRootWindow(display), argv[1]);
    if (!window)
    {
      sleepMs(100);
    }
  }
  if (!window)
  {
    std::fprintf(stderr, "no window named '%s...' appeared\n", argv[1]);
    XCloseDisplay(display);
    return 1;
  }
  for (int a = 2; a < argc; ++a)
  {
    const std::string item = argv[a];
    if (item.rfind("key:", 0) == 0)
    {
      std::string rest = item.substr(4);
      int holdMs = 100;
      if (const std::size_t colon = rest.find(':'); colon != std::string::npos)
      {
        holdMs = std::atoi(rest.c_str() + colon + 1);
        rest = rest.substr(0, colon);
      }
      const KeySym sym = XStringToKeysym(rest.c_str());
      if (sym == NoSymbol)
      {
        std::fprintf(stderr, "unknown keysym '%s'\n", rest.c_str());
        XCloseDisplay(display);
        return 2;
      }
      sendKey(display, window, sym, true);
      sleepMs(holdMs);
      sendKey(display, window, sym, false);
      sleepMs(50);
    }
    else if (item.rfind("drag:", 0) == 0)
    {
      int dx = 0;
      int dy = 0;
      if (std::sscanf(item.c_str(), "drag:%d:%d", &dx, &dy) != 2)
      {
        std::fprintf(stderr, "bad drag '%s'\n", item.c_str());
        XCloseDisplay(display);
        return 2;
      }
      // From the middle of a small window, so that the drag stays inside it.
      const int x0 = 80;
      const int y0 = 90;
      XWarpPointer(display, None, window, 0, 0, 0, 0, x0, y0);
      sendButton(display, window, true, x0, y0);
      for (int s = 1; s <= 10; ++s)
      {
        sleepMs(30);
        sendMotion(display, window, x0 + dx * s / 10, y0 + dy * s / 10);
      }
      sleepMs(30);
      sendButton(display, window, false, x0 + dx, y0 + dy);
      sleepMs(50);
    }
    else if (item.rfind("sleep:", 0) == 0)
    {
      sleepMs(std::atoi(item.c_str() + 6));
    }
    else
    {
      std::fprintf(stderr, "bad item '%s'\n", item.c_str());
      XCloseDisplay(display);
      return 2;
    }
  }
  XCloseDisplay(display);
  return 0;
}
