/* Shim robustness: what a careless program does to the drop-in libraries.
 *
 *   robustness no_context        gl* before any context exists
 *   robustness exit_in_begin     exit() between glBegin and glEnd; an atexit handler calls gl*
 *   robustness exit_no_cleanup   exit() inside glBegin with the context never destroyed
 *   robustness destroy_current   OSMesaDestroyContext on the current context, then gl*
 *   robustness destroy_in_begin  the same between glBegin and glEnd
 *   robustness threads           one context made current on two threads in turn (released with
 *                                OSMesaMakeCurrent(NULL, NULL, ...)); a third thread without a
 *                                context calls gl* while the main thread has one
 *
 * Each case checks what it can itself (return values, glGetError, pixels) and prints "ok <case>"
 * on stdout; run_case.cmake checks the exit status and the messages on stderr. Linked against
 * build/lib's libOSMesa.so.8, and the no_context case also against libGL.so.1 (NO_OSMESA). */
#include <GL/gl.h>
#ifndef NO_OSMESA
#include <GL/osmesa.h>
#include <pthread.h>
#endif

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int failures = 0;

#define CHECK(cond)                                                                  \
    do {                                                                             \
        if (!(cond)) {                                                               \
            fprintf(stdout, "FAILED: %s (line %d)\n", #cond, __LINE__);              \
            ++failures;                                                              \
        }                                                                            \
    } while (0)

/* a spread of entry points with no current context: none may crash; queries answer 0 / NULL */
static void calls_without_context(void)
{
    GLfloat m[16];
    GLint vp[4] = { -1, -1, -1, -1 };
    unsigned char px[4] = { 7, 7, 7, 7 };
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glEnable(GL_LIGHTING);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 1.0f, 1.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(0.0f, 0.0f, 0.0f);
    glVertex3f(1.0f, 0.0f, 0.0f);
    glVertex3f(0.0f, 1.0f, 0.0f);
    glEnd();
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    glGetIntegerv(GL_VIEWPORT, vp);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glFlush();
    glFinish();
    CHECK(glGetError() == GL_NO_ERROR);
    CHECK(glGetString(GL_RENDERER) == NULL);
    CHECK(glIsEnabled(GL_LIGHTING) == GL_FALSE);
    CHECK(vp[0] == -1 && vp[3] == -1); /* nothing written through the pointer */
    CHECK(px[0] == 7);
}

#ifndef NO_OSMESA

enum { W = 16, H = 16 };

static OSMesaContext make_context(unsigned char *buf)
{
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    CHECK(c != NULL);
    if (c) CHECK(OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H) == GL_TRUE);
    return c;
}

/* clears to a colour and draws a triangle over the lower-left half; returns 1 if the buffer shows it */
static int draw_and_check(const unsigned char *buf, float r, float g, float b)
{
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(r, g, b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.0f, 0.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    glVertex2f(0.0f, 0.0f); glVertex2f(16.0f, 0.0f); glVertex2f(0.0f, 16.0f);
    glEnd();
    glFinish();
    const unsigned char *lo = buf + (1 * W + 1) * 4, *hi = buf + ((H - 2) * W + (W - 2)) * 4; /* y up */
    int ok = lo[0] == 0 && lo[2] == 255 && hi[0] == (unsigned char)(r * 255.0f + 0.5f) && hi[1] == (unsigned char)(g * 255.0f + 0.5f);
    if (!ok) printf("pixels: low %u,%u,%u high %u,%u,%u\n", lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
    return ok && glGetError() == GL_NO_ERROR;
}

static unsigned char g_buf[W * H * 4];
static OSMesaContext g_ctx;

static void at_exit_cleanup(void)
{
    /* still inside the glBegin the program exited from */
    glVertex2f(1.0f, 2.0f);
    glEnd();
    glFinish();
    (void)glGetError();
    OSMesaDestroyContext(g_ctx);
    glClear(GL_COLOR_BUFFER_BIT); /* no context any more */
    printf("ok atexit handler\n");
    fflush(stdout);
}

static void *thread_draw(void *arg)
{
    int *result = (int *)arg;
    *result = 0;
    if (OSMesaMakeCurrent(g_ctx, g_buf, GL_UNSIGNED_BYTE, W, H) != GL_TRUE) return NULL;
    if (OSMesaGetCurrentContext() != g_ctx) return NULL;
    *result = draw_and_check(g_buf, 0.0f, 1.0f, 0.0f) ? 1 : 0;
    /* the clear colour is context state: it must survive the hand-over */
    glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    if (OSMesaMakeCurrent(NULL, NULL, 0, 0, 0) != GL_TRUE) *result = 0; /* release, as in Mesa */
    if (OSMesaGetCurrentContext() != NULL) *result = 0;
    return NULL;
}

static void *thread_check_state(void *arg)
{
    int *result = (int *)arg;
    *result = 0;
    if (OSMesaMakeCurrent(g_ctx, g_buf, GL_UNSIGNED_BYTE, W, H) != GL_TRUE) return NULL;
    GLfloat cc[4] = { 0, 0, 0, 0 };
    glGetFloatv(GL_COLOR_CLEAR_VALUE, cc);
    int same = cc[0] > 0.19f && cc[0] < 0.21f && cc[2] > 0.59f && cc[2] < 0.61f;
    *result = same && draw_and_check(g_buf, 1.0f, 0.0f, 0.0f);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    return NULL;
}

static void *thread_no_context(void *arg)
{
    int *result = (int *)arg;
    /* the main thread has a context current: this thread has none, and must not reach it */
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    *result = glGetError() == GL_NO_ERROR && OSMesaGetCurrentContext() == NULL;
    return NULL;
}

#endif /* NO_OSMESA */

int main(int argc, char **argv)
{
    const char *c = argc > 1 ? argv[1] : "";
    if (strcmp(c, "no_context") == 0) {
        calls_without_context();
        calls_without_context(); /* the message is printed once, not per call */
#ifndef NO_OSMESA
    } else if (strcmp(c, "exit_in_begin") == 0 || strcmp(c, "exit_no_cleanup") == 0) {
        g_ctx = make_context(g_buf);
        if (strcmp(c, "exit_in_begin") == 0) atexit(at_exit_cleanup);
        glBegin(GL_TRIANGLES);
        glVertex2f(0.0f, 0.0f);
        printf(failures ? "FAILED before exit\n" : "ok exiting inside glBegin\n");
        fflush(stdout);
        exit(failures ? 1 : 7); /* the test expects exactly 7 */
    } else if (strcmp(c, "destroy_current") == 0 || strcmp(c, "destroy_in_begin") == 0) {
        unsigned char buf[W * H * 4];
        OSMesaContext ctx = make_context(buf);
        CHECK(draw_and_check(buf, 1.0f, 0.0f, 0.0f));
        if (strcmp(c, "destroy_in_begin") == 0) {
            glBegin(GL_TRIANGLES);
            glVertex2f(0.0f, 0.0f);
        }
        OSMesaDestroyContext(ctx);
        CHECK(OSMesaGetCurrentContext() == NULL);
        memset(buf, 0x55, sizeof buf);
        calls_without_context();
        CHECK(buf[0] == 0x55); /* the destroyed context no longer renders into the buffer */
        /* a new context works normally afterwards */
        OSMesaContext ctx2 = make_context(buf);
        CHECK(draw_and_check(buf, 0.0f, 1.0f, 0.0f));
        OSMesaDestroyContext(ctx2);
    } else if (strcmp(c, "threads") == 0) {
        g_ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
        CHECK(g_ctx != NULL);
        int r1 = 0, r2 = 0, r3 = 0;
        pthread_t t;
        CHECK(pthread_create(&t, NULL, thread_draw, &r1) == 0);
        pthread_join(t, NULL);
        CHECK(r1 == 1);
        CHECK(pthread_create(&t, NULL, thread_check_state, &r2) == 0);
        pthread_join(t, NULL);
        CHECK(r2 == 1);
        /* now current on the main thread; a context-less thread must not touch it */
        CHECK(OSMesaMakeCurrent(g_ctx, g_buf, GL_UNSIGNED_BYTE, W, H) == GL_TRUE);
        CHECK(draw_and_check(g_buf, 0.0f, 0.0f, 1.0f));
        CHECK(pthread_create(&t, NULL, thread_no_context, &r3) == 0);
        pthread_join(t, NULL);
        CHECK(r3 == 1);
        CHECK(g_buf[((H - 2) * W + (W - 2)) * 4 + 2] == 255 && g_buf[((H - 2) * W + (W - 2)) * 4] == 0);
        OSMesaDestroyContext(g_ctx);
#endif
    } else {
        fprintf(stderr, "usage: %s CASE (see the source)\n", argv[0]);
        return 2;
    }
    if (failures) return 1;
    printf("ok %s\n", c);
    return 0;
}
