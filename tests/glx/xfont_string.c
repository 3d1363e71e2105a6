/*
 * xfont_string.c - text through glXUseXFont: the server's "fixed" font made
 * into display lists, drawn at two raster positions in two colours, with
 * glCallLists and with one glCallList per character. Plain Xlib and GLX, as
 * old programs did it. Prints "ready" once the frame is swapped, then waits
 * to be killed (the test takes the window with xwd).
 *
 * With -x the same strings are drawn by the X server itself (XDrawString at
 * the baselines the raster positions stand for, in the same colours): the
 * reference glx.xfont compares the GL window with, pixel for pixel.
 *
 * Why the X server and not Mesa: Mesa 22.3 under Xvfb draws every glyph one
 * row above where GL 1.5 section 3.7 puts the bitmap (its lower left corner
 * at floor(raster position - origin)) and the X server draws it. The strings
 * have no spaces: Mesa does not compile the 0x0 glBitmap glXUseXFont makes
 * for a blank glyph (GL_OUT_OF_MEMORY), so its spaces do not advance; softgl
 * advances them (tests/glx/glx_api_tests.cpp checks it).
 */
#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

static void draw_string(GLuint base, const char *s)
{
    glListBase(base);
    glCallLists((GLsizei)strlen(s), GL_UNSIGNED_BYTE, s);
}

static void draw_chars(GLuint base, const char *s)
{
    glListBase(0);
    while (*s)
        glCallList(base + (unsigned char)*s++);
}

/* Colours that 8-bit channels hold exactly, so GL and X agree on them. */
static const unsigned char kBackground[3] = { 26, 26, 77 };
static const unsigned char kLine1[3] = { 255, 230, 51 };
static const unsigned char kLine2[3] = { 102, 255, 153 };
static const char *const kText1 = "glXUseXFont:Hello,GL!";
static const char *const kText2 = "0123456789{}[]()<>?!@#$%&*";
enum { kWidth = 240, kHeight = 64, kX = 6, kY1 = 40, kY2 = 14 };

static void gl_color(const unsigned char *c)
{
    glColor3ub(c[0], c[1], c[2]);
}

static unsigned long x_pixel(const XVisualInfo *vi, const unsigned char *c)
{
    /* TrueColor with 8-bit channels: each channel at its mask's place. */
    unsigned long p = 0;
    int i;
    const unsigned long masks[3] = { vi->red_mask, vi->green_mask, vi->blue_mask };
    for (i = 0; i < 3; i++) {
        unsigned long m = masks[i];
        int shift = 0;
        while (m && !(m & 1)) { m >>= 1; shift++; }
        p |= (unsigned long)c[i] << shift;
    }
    return p;
}

/* The text as the X server draws it: a GL raster position y (bottom up) is
   the baseline of X's row kHeight - y (top down). */
static void draw_with_x(Display *dpy, Window win, const XVisualInfo *vi, XFontStruct *font)
{
    GC gc = XCreateGC(dpy, win, 0, NULL);
    XSetFont(dpy, gc, font->fid);
    XSetForeground(dpy, gc, x_pixel(vi, kBackground));
    XFillRectangle(dpy, win, gc, 0, 0, kWidth, kHeight);
    XSetForeground(dpy, gc, x_pixel(vi, kLine1));
    XDrawString(dpy, win, gc, kX, kHeight - kY1, kText1, (int)strlen(kText1));
    XSetForeground(dpy, gc, x_pixel(vi, kLine2));
    XDrawString(dpy, win, gc, kX, kHeight - kY2, kText2, (int)strlen(kText2));
    XFreeGC(dpy, gc);
    XSync(dpy, False);
}

int main(int argc, char **argv)
{
    const int with_x = argc > 1 && strcmp(argv[1], "-x") == 0;
    int attribs[] = { GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, None };
    Display *dpy = XOpenDisplay(NULL);
    XVisualInfo *vi;
    XSetWindowAttributes wa;
    Window win;
    GLXContext ctx;
    XFontStruct *font;
    GLuint base;

    if (!dpy) { fprintf(stderr, "no display\n"); return 1; }
    vi = glXChooseVisual(dpy, DefaultScreen(dpy), attribs);
    if (!vi) { fprintf(stderr, "no visual\n"); return 1; }
    memset(&wa, 0, sizeof wa);
    wa.event_mask = StructureNotifyMask;
    wa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, kWidth, kHeight, 0, vi->depth,
                        InputOutput, vi->visual, CWColormap | CWEventMask, &wa);
    XStoreName(dpy, win, "xfont");
    XMapWindow(dpy, win);
    for (;;) { /* drawing before the map would be lost */
        XEvent e;
        XNextEvent(dpy, &e);
        if (e.type == MapNotify) break;
    }
    font = XLoadQueryFont(dpy, "fixed");
    if (!font) { fprintf(stderr, "no font 'fixed'\n"); return 1; }
    if (with_x) {
        draw_with_x(dpy, win, vi, font);
        printf("ready\n");
        fflush(stdout);
        for (;;) {
            while (XPending(dpy)) { XEvent e; XNextEvent(dpy, &e); }
            usleep(20000);
        }
    }
    ctx = glXCreateContext(dpy, vi, NULL, True);
    glXMakeCurrent(dpy, win, ctx);
    printf("GL_RENDERER: %s\n", (const char *)glGetString(GL_RENDERER));

    base = glGenLists(256);
    glXUseXFont(font->fid, 0, 256, (int)base);

    glViewport(0, 0, kWidth, kHeight);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, kWidth, 0, kHeight, -1, 1);
    glClearColor(kBackground[0] / 255.0f, kBackground[1] / 255.0f, kBackground[2] / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    gl_color(kLine1);
    glRasterPos2i(kX, kY1);
    draw_string(base, kText1);
    gl_color(kLine2);
    glRasterPos2i(kX, kY2);
    draw_chars(base, kText2);
    glXSwapBuffers(dpy, win);
    glFinish();
    printf("GL error: 0x%x\nready\n", glGetError());
    fflush(stdout);
    for (;;) {
        while (XPending(dpy)) { XEvent e; XNextEvent(dpy, &e); }
        usleep(20000);
    }
}
