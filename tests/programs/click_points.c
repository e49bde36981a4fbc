/* click_points: single-buffered; the display callback only clears and draws
   a border, and each left click draws a square at the mouse position straight
   from the mouse callback (as many course programs do); dragging paints; the
   right button has a colour menu. The tests feed clicks and menu choices. */
#include <GL/glut.h>
#include <GL/glu.h>

static int width = 300, height = 300;
static GLfloat red = 1.0f, green = 1.0f, blue = 1.0f;

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.6f, 0.6f, 0.6f);
    glBegin(GL_LINE_LOOP);
    glVertex2f(2.5f, 2.5f);
    glVertex2f((float)width - 2.5f, 2.5f);
    glVertex2f((float)width - 2.5f, (float)height - 2.5f);
    glVertex2f(2.5f, (float)height - 2.5f);
    glEnd();
    glFlush();
}

static void square(int x, int y)
{
    float fy = (float)(height - y);
    glColor3f(red, green, blue);
    glRectf((float)x - 8.0f, fy - 8.0f, (float)x + 8.0f, fy + 8.0f);
    glFlush();
}

static void mouse(int button, int state, int x, int y)
{
    if (button == GLUT_LEFT_BUTTON && state == GLUT_DOWN) square(x, y);
    if (button == GLUT_MIDDLE_BUTTON && state == GLUT_DOWN) display();
}

static void drag(int x, int y)
{
    square(x, y);
}

static void menu(int value)
{
    red = (value & 1) ? 1.0f : 0.2f;
    green = (value & 2) ? 1.0f : 0.2f;
    blue = (value & 4) ? 1.0f : 0.2f;
}

static void reshape(int w, int h)
{
    width = w;
    height = h;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, (double)w, 0.0, (double)h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    int colours;
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(width, height);
    glutCreateWindow("click_points");
    glClearColor(0.0f, 0.0f, 0.3f, 0.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMouseFunc(mouse);
    glutMotionFunc(drag);
    colours = glutCreateMenu(menu);
    glutAddMenuEntry("red", 1);
    glutAddMenuEntry("green", 2);
    glutAddMenuEntry("yellow", 3);
    glutAddMenuEntry("white", 7);
    (void)colours;
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    glutMainLoop();
    return 0;
}
