/* lines_stipple: line stipple patterns and factors, wide lines, a stippled
   strip (the pattern continues across segments) against separate segments
   (it restarts), a line loop, and points of several sizes. */
#include <GL/glut.h>
#include <GL/glu.h>

static void segment(GLfloat x1, GLfloat y1, GLfloat x2, GLfloat y2)
{
    glBegin(GL_LINES);
    glVertex2f(x1, y1);
    glVertex2f(x2, y2);
    glEnd();
}

static void display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 1.0f);

    /* row 1: three patterns, width 1 */
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(1, 0x0101); /* dotted */
    segment(50.0f, 375.0f, 150.0f, 375.0f);
    glLineStipple(1, 0x00FF); /* dashed */
    segment(150.0f, 375.0f, 250.0f, 375.0f);
    glLineStipple(1, 0x1C47); /* dash dot dash */
    segment(250.0f, 375.0f, 350.0f, 375.0f);

    /* row 2: the same patterns, wide lines */
    glLineWidth(5.0f);
    glColor3f(1.0f, 0.6f, 0.2f);
    glLineStipple(1, 0x0101);
    segment(50.0f, 325.0f, 150.0f, 325.0f);
    glLineStipple(1, 0x00FF);
    segment(150.0f, 325.0f, 250.0f, 325.0f);
    glLineStipple(1, 0x1C47);
    segment(250.0f, 325.0f, 350.0f, 325.0f);
    glLineWidth(1.0f);

    /* row 3: a strip of 6 segments, the pattern runs on */
    glColor3f(0.3f, 1.0f, 0.3f);
    glLineStipple(1, 0x1C47);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 7; ++i) glVertex2f(50.0f + (GLfloat)i * 50.0f, 275.0f + (GLfloat)(i % 2) * 10.0f);
    glEnd();

    /* row 4: six separate segments, the pattern restarts on each */
    for (i = 0; i < 6; ++i)
        segment(50.0f + (GLfloat)i * 50.0f, 225.0f, 50.0f + (GLfloat)(i + 1) * 50.0f, 225.0f);

    /* row 5: one segment with stipple factor 5 */
    glColor3f(0.4f, 0.6f, 1.0f);
    glLineStipple(5, 0x1C47);
    segment(50.0f, 175.0f, 350.0f, 175.0f);

    /* a stippled loop with diagonal sides, with colour interpolated */
    glLineStipple(2, 0x3F07);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_LINE_LOOP);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex2f(60.0f, 40.0f);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex2f(180.0f, 60.0f);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex2f(160.0f, 140.0f);
    glColor3f(1.0f, 1.0f, 0.0f);
    glVertex2f(70.0f, 120.0f);
    glEnd();
    glDisable(GL_LINE_STIPPLE);

    /* points of size 1..6 */
    glColor3f(1.0f, 0.3f, 0.8f);
    for (i = 1; i <= 6; ++i) {
        glPointSize((GLfloat)i);
        glBegin(GL_POINTS);
        glVertex2f(200.0f + (GLfloat)i * 25.0f, 100.0f);
        glVertex2f(200.5f + (GLfloat)i * 25.0f, 60.5f);
        glEnd();
    }
    glPointSize(1.0f);
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, (GLdouble)w, 0.0, (GLdouble)h);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(400, 400);
    glutCreateWindow("lines_stipple");
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glShadeModel(GL_FLAT);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
