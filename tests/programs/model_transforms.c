/* model_transforms: one triangle drawn four times - as given (solid outline),
   translated (dashed), scaled (long dashes) and rotated (dotted) - to show
   what each modelling transformation does. Keys t/s/r move the copies. */
#include <stdlib.h>
#include <GL/glut.h>

static GLfloat shift = -20.0f, stretch = 1.5f, turn = 90.0f;

static void triangle(void)
{
    glBegin(GL_LINE_LOOP);
    glVertex2f(0.0f, 25.0f);
    glVertex2f(25.0f, -25.0f);
    glVertex2f(-25.0f, -25.0f);
    glEnd();
}

static void filledTriangle(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(0.8f, 0.2f, 0.2f);
    glVertex2f(0.0f, 25.0f);
    glColor3f(0.2f, 0.8f, 0.2f);
    glVertex2f(25.0f, -25.0f);
    glColor3f(0.2f, 0.2f, 0.8f);
    glVertex2f(-25.0f, -25.0f);
    glEnd();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();

    /* the original, filled, with its outline */
    filledTriangle();
    glColor3f(1.0f, 1.0f, 1.0f);
    triangle();

    glEnable(GL_LINE_STIPPLE);

    glLineStipple(1, 0xF0F0);
    glLoadIdentity();
    glTranslatef(shift, 0.0f, 0.0f);
    triangle();

    glLineStipple(1, 0xF00F);
    glLoadIdentity();
    glScalef(stretch, 0.5f, 1.0f);
    triangle();

    glLineStipple(1, 0x8888);
    glLoadIdentity();
    glRotatef(turn, 0.0f, 0.0f, 1.0f);
    glColor3f(1.0f, 1.0f, 0.0f);
    triangle();

    /* the order matters: rotate-then-translate and translate-then-rotate */
    glLineStipple(2, 0xAAAA);
    glLoadIdentity();
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glTranslatef(50.0f, 0.0f, 0.0f);
    glColor3f(0.0f, 1.0f, 1.0f);
    triangle();
    glLoadIdentity();
    glTranslatef(50.0f, 0.0f, 0.0f);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glColor3f(1.0f, 0.0f, 1.0f);
    triangle();

    glDisable(GL_LINE_STIPPLE);
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-50.0, 50.0, -50.0 * (GLfloat)h / (GLfloat)w, 50.0 * (GLfloat)h / (GLfloat)w, -1.0, 1.0);
    else
        glOrtho(-50.0 * (GLfloat)w / (GLfloat)h, 50.0 * (GLfloat)w / (GLfloat)h, -50.0, 50.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 't': shift -= 5.0f; break;
    case 's': stretch += 0.25f; break;
    case 'r': turn += 15.0f; break;
    case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(300, 300);
    glutCreateWindow("model_transforms");
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glShadeModel(GL_SMOOTH);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
