/* glew_init: a program in the GLEW style - #include <GL/glew.h> before the
   GLUT header, glewInit() after the window exists, then the GLEW_* flags
   decide what may be used. Built with -lGLEW -lGL -lglut.

   fixedgl has no GLX (its windows are OSMesa contexts), so glewInit() gets
   through its GL part (GL_VERSION, GL_EXTENSIONS and every entry point, all
   resolved with glXGetProcAddressARB) and then returns
   GLEW_ERROR_NO_GLX_DISPLAY from its GLX part. The GL flags are set by then;
   this program checks that they tell what fixedgl's GL_VERSION and
   GL_EXTENSIONS say, and exits non-zero otherwise. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <GL/glew.h>
#include <GL/glut.h>

static int failures = 0;

static void expect(int ok, const char *what)
{
    if (!ok) {
        fprintf(stderr, "glew_init: FAILED: %s\n", what);
        ++failures;
    }
}

static int listed(const char *extensions, const char *name)
{
    size_t n = strlen(name);
    const char *p = extensions;
    while ((p = strstr(p, name)) != NULL) {
        if ((p == extensions || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return 1;
        p += n;
    }
    return 0;
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.2f, 0.2f);
    glVertex2f(-0.8f, -0.8f);
    glColor3f(0.2f, 1.0f, 0.2f);
    glVertex2f(0.8f, -0.8f);
    glColor3f(0.2f, 0.2f, 1.0f);
    glVertex2f(0.0f, 0.8f);
    glEnd();
    glFlush();
}

int main(int argc, char **argv)
{
    GLenum err;
    const char *version, *extensions;
    int major = 0, minor = 0;

    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(200, 200);
    glutCreateWindow("glew_init");

    err = glewInit();
    printf("glewInit: %u (%s)\n", (unsigned)err, (const char *)glewGetErrorString(err));
    printf("GLEW %s\n", (const char *)glewGetString(GLEW_VERSION));
    expect(err == GLEW_OK || err == GLEW_ERROR_NO_GLX_DISPLAY, "glewInit returns GLEW_OK or GLEW_ERROR_NO_GLX_DISPLAY");

    version = (const char *)glGetString(GL_VERSION);
    extensions = (const char *)glGetString(GL_EXTENSIONS);
    expect(version != NULL && sscanf(version, "%d.%d", &major, &minor) == 2, "GL_VERSION is major.minor");
    expect(extensions != NULL, "GL_EXTENSIONS is a string");
    if (!version || !extensions) return 1;
    printf("GL_VERSION %s\nGL_EXTENSIONS %s\n", version, extensions);

    expect(GLEW_VERSION_1_1, "GLEW_VERSION_1_1");
    expect(!GLEW_VERSION_1_2 == (major == 1 && minor < 2), "GLEW_VERSION_1_2 follows GL_VERSION");
    expect(!GLEW_EXT_rescale_normal == !listed(extensions, "GL_EXT_rescale_normal"),
           "GLEW_EXT_rescale_normal follows GL_EXTENSIONS");
    expect(!GLEW_EXT_separate_specular_color == !listed(extensions, "GL_EXT_separate_specular_color"),
           "GLEW_EXT_separate_specular_color follows GL_EXTENSIONS");
    expect(!GLEW_EXT_texture_object == !listed(extensions, "GL_EXT_texture_object"),
           "GLEW_EXT_texture_object follows GL_EXTENSIONS");
    expect(!GLEW_ARB_multitexture == !listed(extensions, "GL_ARB_multitexture"),
           "GLEW_ARB_multitexture follows GL_EXTENSIONS");
    /* a GL 1.2 entry point GLEW resolved through glXGetProcAddressARB; it is
       exported (a stub while unimplemented), so the pointer is set */
    expect(glDrawRangeElements != NULL || !GLEW_VERSION_1_2, "glDrawRangeElements with GL 1.2");
    if (failures) return 1;

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
