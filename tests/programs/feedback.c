/* feedback: feedback mode. The scene (a line strip, a triangle and two
   points, with glPassThrough markers between them) is first drawn in
   GL_FEEDBACK mode with GL_3D_COLOR: nothing is rasterised; instead the
   buffer receives, per primitive, a token and its vertices transformed to
   window coordinates with their colours. The program prints the buffer,
   then draws the scene for real and marks each vertex the feedback
   reported with a small white square outline. The right part of the
   strip and of the triangle leaves the window, so the feedback shows the
   clipped vertices. 'r' turns the scene, 's' shifts it to the left
   (then the left end is clipped instead). */
#include <stdio.h>
#include <stdlib.h>
#include <GL/glut.h>
#include <GL/glu.h>

#define FEEDBACK_SIZE 1024
static GLfloat feedBuffer[FEEDBACK_SIZE];
static GLint feedCount = 0;
static GLfloat angle = 0.0f, shift = 0.0f;

static void drawScene(void)
{
    glPushMatrix();
    glTranslatef(shift, 0.0f, 0.0f);
    glTranslatef(120.0f, 100.0f, 0.0f); /* turn about the window centre */
    glRotatef(angle, 0.0f, 0.0f, 1.0f);
    glTranslatef(-120.0f, -100.0f, 0.0f);
    glBegin(GL_LINE_STRIP);
    glColor3f(1.0f, 1.0f, 0.0f);
    glVertex2f(30.0f, 30.0f);
    glColor3f(0.0f, 1.0f, 1.0f);
    glVertex2f(80.0f, 110.0f);
    glColor3f(1.0f, 0.0f, 1.0f);
    glVertex2f(130.0f, 40.0f);
    glVertex2f(270.0f, 130.0f);
    glEnd();
    glPassThrough(1.0f);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.3f, 0.3f);
    glVertex2f(150.0f, 150.0f);
    glColor3f(0.3f, 1.0f, 0.3f);
    glVertex2f(260.0f, 170.0f);
    glColor3f(0.3f, 0.3f, 1.0f);
    glVertex2f(190.0f, 190.0f);
    glEnd();
    glPassThrough(2.0f);
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(40.0f, 170.0f);
    glVertex2f(70.0f, 150.0f);
    glEnd();
    glPopMatrix();
}

/* print one vertex of GL_3D_COLOR: x, y, z, then r, g, b, a */
static int printVertex(const GLfloat *v)
{
    printf("    %.2f %.2f %.4f  colour %.3f %.3f %.3f %.3f\n",
           v[0], v[1], v[2], v[3], v[4], v[5], v[6]);
    return 7;
}

static void printBuffer(void)
{
    GLint i = 0;
    int j, n;
    printf("feedback: %d values\n", feedCount);
    while (i < feedCount) {
        GLfloat token = feedBuffer[i++];
        if (token == GL_PASS_THROUGH_TOKEN) {
            printf("  GL_PASS_THROUGH_TOKEN %.1f\n", feedBuffer[i++]);
        } else if (token == GL_POINT_TOKEN) {
            printf("  GL_POINT_TOKEN\n");
            i += printVertex(&feedBuffer[i]);
        } else if (token == GL_LINE_TOKEN || token == GL_LINE_RESET_TOKEN) {
            printf("  %s\n", token == GL_LINE_TOKEN ? "GL_LINE_TOKEN" : "GL_LINE_RESET_TOKEN");
            i += printVertex(&feedBuffer[i]);
            i += printVertex(&feedBuffer[i]);
        } else if (token == GL_POLYGON_TOKEN) {
            n = (int)feedBuffer[i++];
            printf("  GL_POLYGON_TOKEN %d\n", n);
            for (j = 0; j < n; j++) i += printVertex(&feedBuffer[i]);
        } else {
            printf("  unexpected token %.1f\n", token);
            break;
        }
    }
}

/* a small square outline around each vertex the feedback reported */
static void markVertex(const GLfloat *v)
{
    glBegin(GL_LINE_LOOP);
    glVertex2f(v[0] - 3.5f, v[1] - 3.5f);
    glVertex2f(v[0] + 3.5f, v[1] - 3.5f);
    glVertex2f(v[0] + 3.5f, v[1] + 3.5f);
    glVertex2f(v[0] - 3.5f, v[1] + 3.5f);
    glEnd();
}

static void drawMarks(void)
{
    GLint i = 0;
    int j, n;
    glColor3f(1.0f, 1.0f, 1.0f);
    while (i < feedCount) {
        GLfloat token = feedBuffer[i++];
        if (token == GL_PASS_THROUGH_TOKEN) {
            i++;
        } else if (token == GL_POINT_TOKEN) {
            markVertex(&feedBuffer[i]);
            i += 7;
        } else if (token == GL_LINE_TOKEN || token == GL_LINE_RESET_TOKEN) {
            markVertex(&feedBuffer[i]);
            markVertex(&feedBuffer[i + 7]);
            i += 14;
        } else if (token == GL_POLYGON_TOKEN) {
            n = (int)feedBuffer[i++];
            for (j = 0; j < n; j++, i += 7) markVertex(&feedBuffer[i]);
        } else {
            break;
        }
    }
}

static void display(void)
{
    glFeedbackBuffer(FEEDBACK_SIZE, GL_3D_COLOR, feedBuffer);
    (void)glRenderMode(GL_FEEDBACK);
    drawScene();
    feedCount = glRenderMode(GL_RENDER);
    if (feedCount < 0) feedCount = 0; /* overflow */
    printBuffer();

    glClear(GL_COLOR_BUFFER_BIT);
    drawScene();
    /* the marks are in window coordinates: draw them with an identity
       modelview (the projection maps 1 unit to 1 pixel) */
    drawMarks();
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)w, 0.0, (double)h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'r': angle += 15.0f; break;
    case 's': shift -= 40.0f; break;
    case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(240, 200);
    glutCreateWindow("feedback");
    glClearColor(0.0f, 0.0f, 0.2f, 0.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
