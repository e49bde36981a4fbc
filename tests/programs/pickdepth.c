/* pickdepth: picking among overlapping objects. Three rectangles at
   different depths overlap; a left click selects (GL_SELECT, gluPickMatrix)
   and every rectangle under the pointer gives a hit record with its depth
   range. The program prints the hits and picks the nearest one (smallest
   minimum depth), which is then drawn outlined in white and brought up to
   full brightness; a click on the background clears the choice. */
#include <stdio.h>
#include <stdlib.h>
#include <GL/glut.h>
#include <GL/glu.h>

#define BUFSIZE 128
static int chosen = -1;

static void drawRects(GLenum mode)
{
    static const GLfloat colours[3][3] = {
        { 0.9f, 0.6f, 0.1f }, { 0.2f, 0.7f, 0.9f }, { 0.8f, 0.3f, 0.8f }
    };
    static const GLint rects[3][4] = { { 2, 2, 6, 6 }, { 3, 1, 7, 5 }, { 1, 3, 5, 7 } };
    static const GLint depths[3] = { 0, -1, -2 };
    int r;
    for (r = 0; r < 3; r++) {
        GLfloat shade = (r == chosen) ? 1.0f : 0.6f;
        if (mode == GL_SELECT) glLoadName((GLuint)r);
        glColor3f(colours[r][0] * shade, colours[r][1] * shade, colours[r][2] * shade);
        glBegin(GL_QUADS);
        glVertex3i(rects[r][0], rects[r][1], depths[r]);
        glVertex3i(rects[r][2], rects[r][1], depths[r]);
        glVertex3i(rects[r][2], rects[r][3], depths[r]);
        glVertex3i(rects[r][0], rects[r][3], depths[r]);
        glEnd();
        if (mode == GL_RENDER && r == chosen) {
            glColor3f(1.0f, 1.0f, 1.0f);
            glBegin(GL_LINE_LOOP);
            glVertex3f((GLfloat)rects[r][0] + 0.05f, (GLfloat)rects[r][1] + 0.05f, (GLfloat)depths[r] + 0.1f);
            glVertex3f((GLfloat)rects[r][2] - 0.05f, (GLfloat)rects[r][1] + 0.05f, (GLfloat)depths[r] + 0.1f);
            glVertex3f((GLfloat)rects[r][2] - 0.05f, (GLfloat)rects[r][3] - 0.05f, (GLfloat)depths[r] + 0.1f);
            glVertex3f((GLfloat)rects[r][0] + 0.05f, (GLfloat)rects[r][3] - 0.05f, (GLfloat)depths[r] + 0.1f);
            glEnd();
        }
    }
}

/* hit records: names, z1, z2 (depths scaled to 0..2^32-1), then the names */
static void processHits(GLint hits, const GLuint buffer[])
{
    const GLuint *ptr = buffer;
    GLuint best = 0xffffffffu;
    GLint h;
    chosen = -1;
    printf("pickdepth: %d hit(s)\n", hits);
    for (h = 0; h < hits; h++) {
        GLuint names = ptr[0], z1 = ptr[1], z2 = ptr[2], k;
        printf("  z1 %.6f z2 %.6f names:", (double)z1 / 4294967295.0, (double)z2 / 4294967295.0);
        for (k = 0; k < names; k++) printf(" %u", ptr[3 + k]);
        printf("\n");
        if (names > 0 && z1 < best) {
            best = z1;
            chosen = (int)ptr[3 + names - 1];
        }
        ptr += 3 + names;
    }
    printf("  nearest: %d\n", chosen);
}

static void mouse(int button, int state, int x, int y)
{
    GLuint selectBuf[BUFSIZE];
    GLint viewport[4];
    GLint hits;
    if (button != GLUT_LEFT_BUTTON || state != GLUT_DOWN) return;
    glGetIntegerv(GL_VIEWPORT, viewport);
    glSelectBuffer(BUFSIZE, selectBuf);
    (void)glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    gluPickMatrix((GLdouble)x, (GLdouble)(viewport[3] - y), 5.0, 5.0, viewport);
    glOrtho(0.0, 8.0, 0.0, 8.0, -0.5, 2.5);
    drawRects(GL_SELECT);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    hits = glRenderMode(GL_RENDER);
    processHits(hits, selectBuf);
    glutPostRedisplay();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    drawRects(GL_RENDER);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 8.0, 0.0, 8.0, -0.5, 2.5);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(200, 200);
    glutCreateWindow("pickdepth");
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_FLAT);
    glDepthRange(0.0, 1.0);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMouseFunc(mouse);
    glutMainLoop();
    return 0;
}
